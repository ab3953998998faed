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

FloatPolygon float_polygon(glm::dvec3 P, glm::dvec3 n, const std::vector<glm::dvec3>& vertices,
                           const std::vector<glm::dvec3>& lights) {
    FloatPolygon f;
    f.center = float_disc_center(P, n, lights);
    const glm::vec3 moved = f.center - glm::vec3(P);
    for (const glm::dvec3& v : vertices) f.vertices.push_back(glm::vec3(v) + moved);
    return f;
}

bool float_outline_holds(glm::vec3 center, const std::vector<glm::vec3>& vertices, glm::dvec3 n) {
    const size_t count = vertices.size();
    int left = 0, right = 0;
    for (size_t i = 0; i < count; ++i) {
        const glm::dvec3 a = glm::dvec3(vertices[i]) - glm::dvec3(center);
        const glm::dvec3 b = glm::dvec3(vertices[(i + 1) % count]) - glm::dvec3(center);
        const glm::dvec3 c = glm::dvec3(vertices[(i + 2) % count]) - glm::dvec3(center);
        const double turn = glm::dot(glm::cross(b - a, c - b), n);
        left += turn > 0.0, right += turn < 0.0;
    }
    return left == int(count) || right == int(count);
}

float float_cylinder_radius(glm::dvec3 C, glm::dvec3 axis, double r, const std::vector<glm::dvec3>& lights) {
    float rf = float(r);
    const glm::vec3 Cf(C), af(axis);
    for (const glm::dvec3& L : lights) {
        const glm::dvec3 V = L - C;
        if (!(glm::length(V - glm::dot(V, axis) * axis) > r)) continue;
        const glm::vec3 Vf = glm::vec3(L) - Cf;
        const float across = glm::length(Vf - glm::dot(Vf, af) * af);
        // 2 ULP inside the light's distance: the least that keeps the tie apart (measured: 8 ULP, the
        // sphere's margin, moved a light 1e-7 r away by 4e-6 of rel-L1, 2 ULP by 1.5e-7).
        const float limit = across * (1.0f - std::ldexp(1.0f, -22));
        if (!(rf < limit)) rf = limit;
    }
    return rf > 0.0f ? rf : float(r);
}

bool polygons_need_host_patches(const std::vector<Light>& lights, const std::vector<Object>& polygons,
                                glm::dvec3 origin, double extent_half_diagonal) {
    const double eps = std::ldexp(1.0, -24);
    for (const Object& o : polygons)
        for (const Light& l : lights) {
            const double scale =
                std::max({glm::length(l.position - origin), glm::length(o.center - origin), extent_half_diagonal});
            if (8.0 * eps * scale > kPolygonPatchRounding * o.radius) return true;
        }
    return false;
}

}  // namespace srefl
