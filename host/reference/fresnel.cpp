#include "reference/fresnel.hpp"

#include "reference/circle.hpp"
#include "reference/cone.hpp"
#include "reference/cylinder.hpp"
#include "reference/sphere.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>

namespace srefl::ref {

double fresnel_schlick(double r0, double c) {
    const double m = 1.0 - std::clamp(c, 0.0, 1.0);
    const double m2 = m * m;
    return r0 + (1.0 - r0) * (m2 * m2 * m);
}

double fresnel_complex(double n, double k, double c) {
    c = std::clamp(c, 0.0, 1.0);
    const double s2 = 1.0 - c * c;
    const double t0 = n * n - k * k - s2;
    const double ab2 = std::hypot(t0, 2.0 * n * k);  // a^2 + b^2 = |eta^2 - s^2|
    double a, b;
    if (t0 >= 0.0) {
        a = std::sqrt(0.5 * (ab2 + t0));
        b = a > 0.0 ? n * k / a : 0.0;
    } else {
        b = std::sqrt(0.5 * (ab2 - t0));
        a = n * k / b;
    }
    const double rs = ((a - c) * (a - c) + b * b) / ((a + c) * (a + c) + b * b);
    const double bc = b * c;
    const double rp = rs * ((a * c - s2) * (a * c - s2) + bc * bc) / ((a * c + s2) * (a * c + s2) + bc * bc);
    return 0.5 * (rs + rp);
}

double fresnel_factor(const Fresnel& f, double c) {
    switch (f.kind) {
        case FresnelKind::none: return 1.0;
        case FresnelKind::schlick: return fresnel_schlick(f.r0, c);
        case FresnelKind::complex: return fresnel_complex(f.n, f.k, c);
    }
    return 1.0;
}

double incidence_cosine(const Object& o, glm::dvec3 L, glm::dvec3 F) {
    if (o.type == ObjectType::circle || o.type == ObjectType::polygon) {
        const glm::dvec3 d = F - mirror_virtual_light(L, o.center, o.normal);
        const double len = glm::length(d);
        return len > 0.0 ? std::abs(glm::dot(o.normal, d)) / len : 1.0;
    }
    glm::dvec3 S, n;
    if (o.type == ObjectType::sphere) {
        const SphereReflection s = sphere_reflection_point(F, L, o.center, o.radius);
        if (!s.found) return 1.0;
        S = s.S, n = (S - o.center) / o.radius;
    } else if (o.type == ObjectType::cone) {
        const ConeReflection s = cone_reflection_point(F, L, o.center, o.axis, o.radius, o.radius1, o.height);
        if (!s.found) return 1.0;
        S = s.S, n = s.n;
    } else {
        const CylinderReflection s = cylinder_reflection_point(F, L, o.center, o.axis, o.radius, o.height);
        if (!s.found) return 1.0;
        S = s.S;
        const glm::dvec3 w = S - o.center;
        n = glm::normalize(w - glm::dot(w, o.axis) * o.axis);
    }
    const glm::dvec3 toL = L - S;
    const double len = glm::length(toL);
    return len > 0.0 ? std::clamp(std::abs(glm::dot(n, toL)) / len, 0.0, 1.0) : 1.0;
}

double object_fresnel(const Object& o, glm::dvec3 L, glm::dvec3 F) {
    if (o.fresnel.kind == FresnelKind::none) return 1.0;
    return fresnel_factor(o.fresnel, incidence_cosine(o, L, F));
}

}  // namespace srefl::ref
