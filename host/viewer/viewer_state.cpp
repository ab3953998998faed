#include "viewer/viewer_state.hpp"

#include "reference/circle.hpp"
#include "reference/sphere.hpp"
#include "view/view_geometry.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <glm/geometric.hpp>

namespace srefl {
namespace {

// The height the light must stay under for the object: its lowest point.
double lowest_point(const Object& o) {
    if (o.type == ObjectType::sphere) return o.center.y - o.radius;
    if (o.type == ObjectType::polygon) {
        double low = INFINITY;
        for (const glm::dvec3& v : o.vertices) low = std::min(low, v.y);
        return low;
    }
    if (o.type == ObjectType::cone) {
        const double across = std::sqrt(std::max(0.0, 1.0 - o.axis.y * o.axis.y));
        return std::min(o.center.y - 0.5 * o.height * o.axis.y - o.radius * across,
                        o.center.y + 0.5 * o.height * o.axis.y - o.radius1 * across);
    }
    if (o.type == ObjectType::cylinder)
        return o.center.y - o.radius * std::sqrt(std::max(0.0, 1.0 - o.axis.y * o.axis.y)) -
               0.5 * o.height * std::abs(o.axis.y);
    return o.center.y - o.radius * std::sqrt(std::max(0.0, 1.0 - o.normal.y * o.normal.y));
}

// Why the light may not be at L for these objects, or "".
std::string light_refusal(const Scene& scene, glm::dvec3 L) {
    char buf[160];
    if (!(L.y > 0.0)) {
        std::snprintf(buf, sizeof buf, "the light must stay above the floor (y > 0), y = %.2f refused", L.y);
        return buf;
    }
    const double rho = scene.lights.empty() ? 0.0 : scene.lights[0].radius;
    if (rho < 0.0) return "the light's radius must stay >= 0";
    if (rho > 0.0 && !(L.y > rho)) {
        std::snprintf(buf, sizeof buf, "the light sphere must stay above the floor (radius < y = %.2f), radius %.2f refused",
                      L.y, rho);
        return buf;
    }
    for (size_t k = 0; k < scene.objects.size(); ++k) {
        if (rho > 0.0 && light_object_distance(L, scene.objects[k]) < rho) {
            std::snprintf(buf, sizeof buf, "the light sphere must not meet objects[%zu], radius %.2f refused", k, rho);
            return buf;
        }
        const double low = lowest_point(scene.objects[k]);
        if (!(L.y < low)) {
            std::snprintf(buf, sizeof buf, "the light must stay below objects[%zu], a %s (y < %.2f), y = %.2f refused",
                          k, to_string(scene.objects[k].type), low, L.y);
            return buf;
        }
    }
    return "";
}

}  // namespace

ViewerState::ViewerState(const Scene& scene, Method method) : initial_(scene), scene_(scene) {
    settings_.method = method;
    settings_.exposure = auto_exposure(scene);  // fixed: moving the light must not re-expose
}

bool ViewerState::is_key(char key) {
    const char k = char(std::toupper(static_cast<unsigned char>(key)));
    return k != '\0' && std::strchr("KLOYXCASDVBNMGH123RE", k) != nullptr;
}

void ViewerState::rebuild() {
    scene_ = initial_;
    for (Object& o : scene_.objects) {
        if (kind_ && o.type != *kind_) {
            o.type = *kind_;
            o.normal = glm::dvec3(0.0, -1.0, 0.0);  // a sphere turned disc: the paper's horizontal one
            if (o.type == ObjectType::polygon) {
                // A horizontal square inscribed in the object's radius, counter-clockwise about +y
                // (the loaded polygon's convention: host/scene.hpp).
                const double r = o.radius;
                o.vertices = {o.center + glm::dvec3(r, 0, 0), o.center + glm::dvec3(0, 0, -r),
                              o.center + glm::dvec3(-r, 0, 0), o.center + glm::dvec3(0, 0, r)};
                o.normal = glm::dvec3(0.0, 1.0, 0.0);
            } else if (o.type == ObjectType::cylinder) {
                // A can lying along x: half the radius, the diameter long.
                o.axis = glm::dvec3(1.0, 0.0, 0.0);
                o.height = 2.0 * o.radius;
                o.radius *= 0.5;
            }
        }
    }
    if (!scene_.lights.empty()) {
        scene_.lights[0].position.x += light_steps_[0] * kLightStep;
        scene_.lights[0].position.y += light_steps_[1] * kLightStep;
        scene_.lights[0].radius += radius_steps_ * kRadiusStep;
        if (std::abs(scene_.lights[0].radius) < 1e-12) scene_.lights[0].radius = 0.0;  // back to a point exactly
    }
    for (int a = 0; a < 3; ++a) scene_.camera.position[a] += camera_steps_[a] * kCameraStep;
}

std::optional<std::string> ViewerState::apply(char key) {
    const char k = char(std::toupper(static_cast<unsigned char>(key)));
    const ViewerState before = *this;
    int* step = nullptr;
    int delta = 0;
    switch (k) {
        case 'K': kind_ = ObjectType::circle; break;
        case 'L': kind_ = ObjectType::sphere; break;
        case 'O': {  // cycles circle -> sphere -> polygon -> cylinder -> circle
            const ObjectType now = kind_ ? *kind_ : (scene_.objects.empty() ? ObjectType::cylinder : scene_.objects[0].type);
            kind_ = now == ObjectType::circle   ? ObjectType::sphere
                    : now == ObjectType::sphere ? ObjectType::polygon
                    : now == ObjectType::polygon ? ObjectType::cylinder
                                                 : ObjectType::circle;
            break;
        }
        case 'Y': case 'X': step = &camera_steps_[0], delta = k == 'Y' ? 1 : -1; break;
        case 'C': case 'A': step = &camera_steps_[1], delta = k == 'C' ? 1 : -1; break;
        case 'S': case 'D': step = &camera_steps_[2], delta = k == 'S' ? 1 : -1; break;
        case 'V': case 'B': step = &light_steps_[0], delta = k == 'V' ? 1 : -1; break;
        case 'N': case 'M': step = &light_steps_[1], delta = k == 'N' ? 1 : -1; break;
        case 'G': case 'H': step = &radius_steps_, delta = k == 'G' ? 1 : -1; break;
        case '1': settings_.method = Method::paper; return std::nullopt;
        case '2': settings_.method = Method::exact; return std::nullopt;
        case '3': settings_.method = Method::splat; return std::nullopt;
        case 'R': settings_.reflection_only = !settings_.reflection_only; return std::nullopt;
        case 'E': settings_.filtered_edges = !settings_.filtered_edges; return std::nullopt;  // the staircase, to compare
        default: return std::string("unknown key '") + key + "'";
    }
    if (step) *step += delta;
    rebuild();
    if (!scene_.lights.empty()) {
        const std::string why = light_refusal(scene_, scene_.lights[0].position);
        // Only refuse what this key broke: a scene that starts with the light above an object
        // (valid, it reflects nothing) can still be looked at and moved back.
        if (!why.empty() && light_refusal(before.scene_, before.scene_.lights[0].position).empty()) {
            *this = before;
            return why;
        }
    }
    return std::nullopt;
}

std::string ViewerState::status() const {
    char buf[256];
    std::string s;
    if (scene_.lights.empty()) return "no light";
    const glm::dvec3 L = scene_.lights[0].position;
    std::snprintf(buf, sizeof buf, "light (%.2f, %.2f, %.2f)", L.x, L.y, L.z);
    s += buf;
    if (scene_.lights[0].radius > 0.0) {
        std::snprintf(buf, sizeof buf, " radius %.2f", scene_.lights[0].radius);
        s += buf;
    }
    if (!scene_.objects.empty()) {
        const Object& o = scene_.objects[0];
        std::snprintf(buf, sizeof buf, "  h %.2f", o.center.y - L.y);
        s += buf;
        glm::dvec3 patch(0.0);
        double radius = -1.0;
        if (o.type == ObjectType::circle && std::abs(o.normal.y) == 1.0) {
            patch = ref::circle_patch_paper(L, o.center, o.radius);  // (xs, zs, r1), r1 = -1: none
            radius = patch.z;
            patch = glm::dvec3(patch.x, 0.0, patch.y);
        } else if (o.type == ObjectType::sphere && glm::length(L - o.center) > o.radius && L.y > 0.0) {
            const ref::SpherePatchPaper p = ref::sphere_patch_paper(L, o.center, o.radius, 64);
            if (p.bounded) {
                patch = p.center;
                radius = 0.0;
                for (const glm::dvec3& b : p.boundary) radius += glm::length(b - p.center) / double(p.boundary.size());
            }
        }
        if (radius > 0.0) std::snprintf(buf, sizeof buf, "  patch (%.2f, %.2f) r %.2f", patch.x, patch.z, radius);
        else std::snprintf(buf, sizeof buf, "  no bounded patch");
        s += buf;
        s += std::string("  ") + to_string(o.type);
    }
    s += std::string("  ") + to_string(settings_.method);
    if (settings_.method == Method::splat) s += " (floor drawn exact)";  // view_pass.hpp
    if (settings_.reflection_only) s += "  reflection only";
    if (!settings_.filtered_edges) s += "  edges unfiltered";
    return s;
}

}  // namespace srefl
