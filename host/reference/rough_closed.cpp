#include "reference/rough_closed.hpp"

#include "reference/circle.hpp"
#include "reference/cylinder.hpp"
#include "reference/rough_mirror.hpp"
#include "reference/sphere.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>

namespace srefl::ref {

double rough_lobe_energy(double alpha, double c) { return ggx_g2(alpha, c, c); }

double disc_lobe_share(double s, double d, double r) {
    const double s2 = s * s;
    const double root = std::sqrt((s2 + (d - r) * (d - r)) * (s2 + (d + r) * (d + r)));
    return 0.5 * (1.0 - (s2 + (d - r) * (d + r)) / root);
}

namespace {

// The perfect flat mirror's geometry at F: S0, the point formula at L', the lobe's widths and
// the plane of incidence's tangent e1 (e2 = n x e1).
struct FlatLobe {
    bool lit = false;
    glm::dvec3 S0, e1, e2;
    double E = 0.0, w1 = 0.0, w2 = 0.0, c = 1.0;
};

FlatLobe flat_lobe(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 P, glm::dvec3 n, double alpha) {
    FlatLobe f;
    const double a = glm::dot(L - P, n), b = glm::dot(F - P, n);
    if (!(a * b > 0.0) || !(L.y > 0.0)) return f;
    const glm::dvec3 v = mirror_virtual_light(L, P, n) - F;
    const double d2 = glm::dot(v, v), cN = glm::dot(N, v);
    if (!(cN > 0.0)) return f;
    f.S0 = F + v * (b / (a + b));
    const glm::dvec3 toL = L - f.S0;
    const double dL = glm::length(toL), dF = glm::length(F - f.S0);
    f.c = std::abs(a) / dL;
    const double kappa = 1.0 / dL + 1.0 / dF;
    f.w1 = 2.0 * alpha / (kappa * f.c), f.w2 = 2.0 * alpha * f.c / kappa;
    const double sn = a > 0.0 ? 1.0 : -1.0;
    const glm::dvec3 nn = sn * n;
    glm::dvec3 t = toL - glm::dot(toL, nn) * nn;
    if (!(glm::dot(t, t) > 1e-24 * dL * dL)) {  // normal incidence: any tangent (w1 = w2)
        const glm::dvec3 helper = std::abs(n.x) < 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
        t = glm::cross(n, helper);
    }
    f.e1 = glm::normalize(t);
    f.e2 = glm::cross(n, f.e1);
    f.E = I * cN / (d2 * std::sqrt(d2));
    f.lit = true;
    return f;
}

}  // namespace

double circle_irradiance_rough(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 P, glm::dvec3 n,
                               double r, double R, double alpha) {
    const FlatLobe f = flat_lobe(F, N, L, I, P, n, alpha);
    if (!f.lit) return 0.0;
    const glm::dvec3 q = f.S0 - P;
    const double d = glm::length(q);
    // The lobe's width toward the nearest rim point (q/d), from its two widths.
    const double u1 = d > 0.0 ? glm::dot(q, f.e1) / d : 1.0, u2 = d > 0.0 ? glm::dot(q, f.e2) / d : 0.0;
    const double s = std::sqrt(f.w1 * f.w1 * u1 * u1 + f.w2 * f.w2 * u2 * u2);
    return R * f.E * rough_lobe_energy(alpha, f.c) * disc_lobe_share(s, d, r);
}

double polygon_irradiance_rough(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 P, glm::dvec3 n,
                                const PolygonVertices& V, int count, double R, double alpha) {
    const FlatLobe f = flat_lobe(F, N, L, I, P, n, alpha);
    if (!f.lit) return 0.0;
    // Lambert's view factor of the polygon from a point at unit height over S0, in the
    // coordinates where the lobe is isotropic: sum over the edges of the angle they subtend
    // times the z part of the unit normal of their triangle.
    double sum = 0.0;
    glm::dvec3 prev;
    for (int i = 0; i <= count; ++i) {
        const glm::dvec3 d = V[i % count] - f.S0;
        const glm::dvec3 Ri(glm::dot(d, f.e1) / f.w1, glm::dot(d, f.e2) / f.w2, -1.0);
        if (i > 0) {
            const glm::dvec3 cr = glm::cross(prev, Ri);
            const double len = glm::length(cr);
            if (len > 0.0) sum += std::atan2(len, glm::dot(prev, Ri)) * cr.z / len;
        }
        prev = Ri;
    }
    const double share = std::min(1.0, std::abs(sum) / (2.0 * M_PI));
    return R * f.E * rough_lobe_energy(alpha, f.c) * share;
}

double sphere_irradiance_rough(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C, double r, double R,
                               double alpha) {
    const SphereReflection s = sphere_reflection_point(F, L, C, r);
    if (!s.found) return 0.0;
    const double c = glm::dot(glm::normalize(s.S - C), glm::normalize(L - s.S));
    return rough_lobe_energy(alpha, c) * sphere_irradiance_exact_at(F, N, L, I, C, r, R);
}

double cylinder_irradiance_rough(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C, glm::dvec3 axis,
                                 double r, double h, double R, double alpha) {
    const double unbounded = 1e30;  // the infinite cylinder's reflection point and E
    const CylinderReflection s = cylinder_reflection_point(F, L, C, axis, r, unbounded);
    if (!s.found) return 0.0;
    const double E = cylinder_irradiance_exact_at(F, N, L, I, C, axis, r, unbounded, R);
    if (!(E > 0.0)) return 0.0;
    const glm::dvec3 m = glm::normalize((s.S - C) - glm::dot(s.S - C, axis) * axis);
    const glm::dvec3 toL = L - s.S;
    const double dL = glm::length(toL), dF = glm::length(F - s.S);
    const double c = glm::dot(m, toL) / dL;
    const double kappa = 1.0 / dL + 1.0 / dF;
    // The axis' component along the plane of incidence's tangent e1 and across it.
    glm::dvec3 t = toL - glm::dot(toL, m) * m;
    const double tl = glm::length(t);
    const double a1 = tl > 0.0 ? glm::dot(axis, t) / tl : 0.0, a2 = std::sqrt(std::max(0.0, 1.0 - a1 * a1));
    const double w1 = 2.0 * alpha / (kappa * c), w2 = 2.0 * alpha * c / kappa;
    const double w = std::sqrt(w1 * w1 * a1 * a1 + w2 * w2 * a2 * a2);
    const double z0 = glm::dot(s.S - C, axis);
    auto inside = [&](double t) { return 0.5 * (1.0 + t / std::sqrt(w * w + t * t)); };
    const double share = std::max(0.0, inside(0.5 * h - z0) + inside(0.5 * h + z0) - 1.0);
    return rough_lobe_energy(alpha, c) * E * share;
}

}  // namespace srefl::ref
