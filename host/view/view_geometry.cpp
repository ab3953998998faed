#include "view/view_geometry.hpp"

#include "constants.hpp"
#include "compose/shader_compose.hpp"
#include "reference/camera_view.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace srefl {
namespace {

// The floor quad reaches this far beyond the objects and lights: at 50 units the direct term of
// a light 1 unit up has fallen to 1/125000 of its peak, below one 8-bit step after tone mapping.
constexpr double kFloorMargin = 50.0;
}  // namespace

double auto_exposure(const Scene& scene) {
    double peak = 0.0;  // brightest direct irradiance on the floor: I / y^2, straight under a light
    for (const Light& l : scene.lights)
        if (l.position.y > 0.0) peak = std::max(peak, l.intensity / (l.position.y * l.position.y));
    const double radiance = scene.floor_albedo / kPi * peak;
    return radiance > 0.0 ? 2.0 / radiance : 1.0;
}

glm::dvec3 view_origin(const Scene& scene) {
    glm::dvec3 sum(0.0);
    size_t n = 0;
    for (const Object& o : scene.objects) sum += o.center, ++n;
    if (n == 0)
        for (const Light& l : scene.lights) sum += l.position, ++n;
    if (n == 0) return glm::dvec3(0.0);
    return {sum.x / double(n), 0.0, sum.z / double(n)};
}

glm::dmat4 view_clip_matrix(const Camera& camera, glm::dvec3 origin, int width, int height) {
    const glm::dvec3 eye = camera.position - origin;
    const double distance = glm::length(camera.target - camera.position);  // > 0: the scene's rule
    // The reference's frame (right = forward x +y, or +x looking straight up or down): lookAt
    // with its up gives the same right.
    const ref::CameraFrame frame = ref::camera_frame(camera, width, height);
    const glm::dvec3 forward = frame.forward, up = frame.up;
    const double reach = glm::length(eye) + 2.0 * kFloorMargin;
    const double near_plane = std::max(1e-3, 0.01 * std::min(std::max(distance, 1e-3), reach));
    return glm::perspective(glm::radians(camera.fov_deg), double(width) / double(height), near_plane,
                            reach + kFloorMargin) *
           glm::lookAt(eye, eye + forward, up);
}

std::optional<FloorGrid> visible_floor(const glm::dmat4& clip, double half) {
    constexpr int kGrid = 129;
    const double step = 2.0 * half / (kGrid - 1);
    double x0 = INFINITY, z0 = INFINITY, x1 = -INFINITY, z1 = -INFINITY;
    int inside = 0;
    for (int j = 0; j < kGrid; ++j)
        for (int i = 0; i < kGrid; ++i) {
            const double x = -half + i * step, z = -half + j * step;
            const glm::dvec4 p = clip * glm::dvec4(x, 0.0, z, 1.0);
            if (!(p.w > 0.0) || std::abs(p.x) > p.w || std::abs(p.y) > p.w || std::abs(p.z) > p.w) continue;
            ++inside;
            x0 = std::min(x0, x), z0 = std::min(z0, z), x1 = std::max(x1, x), z1 = std::max(z1, z);
        }
    if (inside < 16) return std::nullopt;
    // 1024 x 1024 "pixels": cull's margin is one pixel, a 1/1024 of the box.
    return FloorGrid{x0 - step, z0 - step, x1 + step, z1 + step, 1024, 1024};
}

double view_floor_half(const Scene& scene, glm::dvec3 origin) {
    double extent = 0.0;  // the floor quad: kFloorMargin beyond every object and light
    for (const Object& o : scene.objects) extent = std::max(extent, glm::length(o.center - origin) + o.radius);
    for (const Light& l : scene.lights) extent = std::max(extent, glm::length(l.position - origin));
    return extent + kFloorMargin;
}

bool view_splits_footprints(const Scene& scene, int width, int height) {
    const glm::dvec3 origin = view_origin(scene);
    const glm::dmat4 clip(glm::mat4(view_clip_matrix(scene.camera, origin, width, height)));
    return view_footprint_aspect(clip, double(float(view_floor_half(scene, origin))), width, height) >
           kFootprintStripAspect / 1.25;
}

double view_footprint_aspect(const glm::dmat4& clip, double half, int width, int height) {
    const glm::dmat4 unclip = glm::inverse(clip);
    // The floor point the ray through window point (x, y) meets; nullopt where it meets none.
    auto hit = [&](double x, double y) -> std::optional<glm::dvec3> {
        const double cx = 2.0 * x / width - 1.0, cy = 2.0 * y / height - 1.0;
        const glm::dvec4 n = unclip * glm::dvec4(cx, cy, -1.0, 1.0), f = unclip * glm::dvec4(cx, cy, 1.0, 1.0);
        const glm::dvec3 p0 = glm::dvec3(n) / n.w, p1 = glm::dvec3(f) / f.w;
        if (!(p0.y > 0.0 && p1.y < 0.0)) return std::nullopt;
        return p0 + (p1 - p0) * (p0.y / (p0.y - p1.y));
    };
    constexpr int kGrid = 65;
    constexpr double e = 1e-3;
    double worst = 0.0;
    for (int j = 0; j < kGrid; ++j)
        for (int i = 0; i < kGrid; ++i) {
            const double x = double(width) * i / (kGrid - 1), y = double(height) * j / (kGrid - 1);
            const auto c = hit(x, y);
            if (!c || std::abs(c->x) > half || std::abs(c->z) > half) continue;
            const auto xm = hit(x - e, y), xp = hit(x + e, y), ym = hit(x, y - e), yp = hit(x, y + e);
            if (!xm || !xp || !ym || !yp) {
                worst = INFINITY;  // a pixel across the horizon
                continue;
            }
            const glm::dvec3 Fx = (*xp - *xm) / (2.0 * e), Fy = (*yp - *ym) / (2.0 * e);
            const double longer2 = std::max(glm::dot(Fx, Fx), glm::dot(Fy, Fy));
            const double area = glm::length(glm::cross(Fx, Fy));
            worst = std::max(worst, area > 0.0 ? longer2 / area : INFINITY);
        }
    return worst;
}

double pixel_floor_size(glm::dvec2 F, const Camera& camera, int height) {
    const double pixel_angle = 2.0 * std::tan(glm::radians(camera.fov_deg) / 2.0) / height;
    const glm::dvec3 d = glm::dvec3(F.x, 0.0, F.y) - camera.position;
    return glm::dot(d, d) * pixel_angle / std::max(camera.position.y, 1e-9);
}

}  // namespace srefl
