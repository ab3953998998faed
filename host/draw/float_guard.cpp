#include "draw/float_guard.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>

namespace srefl {
namespace {

float max_abs(glm::vec3 v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

}  // namespace

glm::vec3 float_disc_center(glm::dvec3 P, glm::dvec3 n, const std::vector<glm::dvec3>& lights) {
    glm::vec3 Pf(P);
    const glm::vec3 nf(n);
    const float ulp = std::ldexp(1.0f, -23);
    for (int step = 0; step < 24; ++step) {
        bool ok = true;
        for (const glm::dvec3& L : lights) {
            const double a = glm::dot(L - P, n);
            if (a == 0.0) continue;
            const float side = a > 0.0 ? 1.0f : -1.0f;
            const glm::vec3 d = glm::vec3(L) - Pf;
            const float margin = 2.0f * ulp * max_abs(d);
            if (side * glm::dot(d, nf) > margin) continue;
            ok = false;
            // Away from this light by a few ULP of the center's coordinates, doubling per try.
            Pf -= side * std::ldexp(std::max(max_abs(Pf), max_abs(d)) * ulp, step) * nf;
        }
        if (ok) break;
    }
    return Pf;
}

float float_sphere_radius(glm::dvec3 C, double r, const std::vector<glm::dvec3>& lights) {
    float rf = float(r);
    const glm::vec3 Cf(C);
    for (const glm::dvec3& L : lights) {
        const float D = glm::length(glm::vec3(L) - Cf);
        const float limit = D * (1.0f - std::ldexp(1.0f, -20));  // 8 ULP inside the light's distance
        if (!(rf < limit)) rf = limit;
    }
    return rf > 0.0f ? rf : float(r);
}

}  // namespace srefl
