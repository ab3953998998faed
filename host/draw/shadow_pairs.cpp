#include "draw/shadow_pairs.hpp"

#include "draw/occlusion_pairs.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>

namespace srefl {

bool blocker_may_shadow_floor(const Light& light, const Object& blocker, double x0, double z0, double x1, double z1) {
    // The points (1 - t) X + t F, X in the ball (L, rho), F in the rectangle: for each t a flat
    // rectangle (1 - t) L + t Rect grown by (1 - t) rho, whose distance from the blocker's center
    // is convex in t (as occlusion_pairs.cpp's floor fan, with the light's sphere as the mirror):
    // golden section over t in [0, 1], the ends included.
    const glm::dvec3 L = light.position, B = blocker.center;
    const double rho = light.radius, rb = bounding_radius(blocker);
    auto g = [&](double t) {
        const double s = 1.0 - t;
        const double ax = s * L.x + t * x0, bx = s * L.x + t * x1, az = s * L.z + t * z0, bz = s * L.z + t * z1;
        const double dx = std::max({ax - B.x, 0.0, B.x - bx}), dz = std::max({az - B.z, 0.0, B.z - bz});
        const double dy = B.y - s * L.y;
        return std::sqrt(dx * dx + dy * dy + dz * dz) - (rb + s * rho);
    };
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    double lo = 0.0, hi = 1.0, m1 = hi - phi * (hi - lo), m2 = lo + phi * (hi - lo), g1 = g(m1), g2 = g(m2);
    for (int k = 0; k < 80; ++k) {
        if (g1 < g2) {
            hi = m2, m2 = m1, g2 = g1, m1 = hi - phi * (hi - lo), g1 = g(m1);
        } else {
            lo = m1, m1 = m2, g1 = g2, m2 = lo + phi * (hi - lo), g2 = g(m2);
        }
    }
    const double best = std::min({g(0.0), g(1.0), g1, g2});
    const double scale = glm::length(B - L) + std::abs(x1 - x0) + std::abs(z1 - z0) + std::abs(x0) + std::abs(z0) + rb + rho;
    return best < 1e-9 * scale;  // slack for the search's rounding
}

bool scene_may_shadow_floor(const Scene& scene, double x0, double z0, double x1, double z1) {
    for (const Light& light : scene.lights)
        for (const Object& o : scene.objects)
            if (light.intensity > 0.0 && blocker_may_shadow_floor(light, o, x0, z0, x1, z1)) return true;
    return false;
}

}  // namespace srefl
