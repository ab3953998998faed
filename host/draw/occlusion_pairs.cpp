#include "draw/occlusion_pairs.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>

namespace srefl {
namespace {

// The minimum over t in [0, 1] of a convex function, by golden section search (80 steps shrink
// [0, 1] below 1e-16), the ends included.
template <class G>
double convex_minimum(G&& g) {
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    double lo = 0.0, hi = 1.0;
    double m1 = hi - phi * (hi - lo), m2 = lo + phi * (hi - lo), g1 = g(m1), g2 = g(m2);
    for (int k = 0; k < 80; ++k) {
        if (g1 < g2) {
            hi = m2, m2 = m1, g2 = g1, m1 = hi - phi * (hi - lo), g1 = g(m1);
        } else {
            lo = m1, m1 = m2, g1 = g2, m2 = lo + phi * (hi - lo), g2 = g(m2);
        }
    }
    return std::min({g(0.0), g(1.0), g1, g2});
}

// Whether the ball (B, rb) meets the union over t in [0, 1] of the balls of radius t rm around
// (1 - t) L + t M: the hull of L and the ball (M, rm) lies in it (a point (1 - t) L + t (M + v),
// |v| <= rm, is within t rm of (1 - t) L + t M). The signed distance is convex in t (a norm of
// an affine map minus an affine function).
bool ball_meets_light_cone(glm::dvec3 B, double rb, glm::dvec3 L, glm::dvec3 M, double rm) {
    const double best = convex_minimum([&](double t) { return glm::length(B - ((1.0 - t) * L + t * M)) - (rb + t * rm); });
    return best < 1e-9 * (glm::length(B - L) + glm::length(M - L) + rb + rm);  // slack for the search's rounding
}

}  // namespace

// For each t a flat rectangle (1 - t) M + t Rect grown by (1 - t) rm. The distance from B to the
// rectangle is convex in t (the rectangles are the slices of one convex set in (t, p)), so the
// signed distance is too.
bool ball_meets_floor_fan(glm::dvec3 B, double rb, glm::dvec3 M, double rm, double x0, double z0, double x1, double z1) {
    auto g = [&](double t) {
        const double s = 1.0 - t;
        const double ax = s * M.x + t * x0, bx = s * M.x + t * x1, az = s * M.z + t * z0, bz = s * M.z + t * z1;
        const double dx = std::max({ax - B.x, 0.0, B.x - bx}), dz = std::max({az - B.z, 0.0, B.z - bz});
        const double dy = B.y - s * M.y;
        return std::sqrt(dx * dx + dy * dy + dz * dz) - (rb + s * rm);
    };
    const double scale = glm::length(B - M) + std::abs(x1 - x0) + std::abs(z1 - z0) + std::abs(x0) + std::abs(z0) + rb + rm;
    return convex_minimum(g) < 1e-9 * scale;
}

double bounding_radius(const Object& o) {
    if (o.type == ObjectType::cone) return std::hypot(std::max(o.radius, o.radius1), 0.5 * o.height);
    return o.type == ObjectType::cylinder ? std::hypot(o.radius, 0.5 * o.height) : o.radius;
}

bool blocker_may_meet_term(const Light& light, const Object& mirror, const Object& blocker, double x0, double z0,
                           double x1, double z1) {
    const glm::dvec3 L = light.position, M = mirror.center, B = blocker.center;
    const double rm = bounding_radius(mirror), rb = bounding_radius(blocker);
    return ball_meets_light_cone(B, rb, L, M, rm) || ball_meets_floor_fan(B, rb, M, rm, x0, z0, x1, z1);
}

bool scene_may_occlude(const Scene& scene, double x0, double z0, double x1, double z1) {
    if (!scene.occlusion || scene.objects.size() < 2) return false;
    for (const Light& light : scene.lights)
        for (size_t j = 0; j < scene.objects.size(); ++j)
            for (size_t k = 0; k < scene.objects.size(); ++k)
                if (k != j && blocker_may_meet_term(light, scene.objects[j], scene.objects[k], x0, z0, x1, z1))
                    return true;
    return false;
}

}  // namespace srefl
