#include "reference/cylinder.hpp"
#include "constants.hpp"

#include "reference/sized_light.hpp"
#include "reference/sphere.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>

namespace srefl::ref {

CylinderReflection cylinder_reflection_point(glm::dvec3 F, glm::dvec3 L, glm::dvec3 C, glm::dvec3 axis, double r,
                                             double h) {
    const glm::dvec3 V = L - C, w = F - C;
    const double La = glm::dot(V, axis), Fa = glm::dot(w, axis);
    const glm::dvec3 Vp = V - La * axis, wp = w - Fa * axis;
    const SphereReflection in_plane = alhazen_reflection_point_relative(Vp, wp, r);
    CylinderReflection res{false, {}, 0.0, 0.0, 0.0};
    if (!in_plane.found) return res;
    const glm::dvec3 Sp = in_plane.S - glm::dot(in_plane.S, axis) * axis;  // exactly perpendicular
    res.s_perp = glm::length(Vp - Sp);
    res.t_perp = glm::length(wp - Sp);
    res.cos_perp = glm::dot(Sp, Vp - Sp) / (r * res.s_perp);
    const double Sa = La + (Fa - La) * res.s_perp / (res.s_perp + res.t_perp);
    res.S = C + Sp + Sa * axis;
    res.found = std::abs(Sa) <= 0.5 * h;
    return res;
}

double cylinder_irradiance_receiver(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C, glm::dvec3 axis,
                                    double r, double h, double R) {
    const CylinderReflection res = cylinder_reflection_point(F, L, C, axis, r, h);
    if (!res.found || !(res.cos_perp > 0.0)) return 0.0;
    const glm::dvec3 dF = res.S - F;
    const double t = glm::length(dF);
    const double facing = glm::dot(N, dF) / t;
    if (!(facing > 0.0)) return 0.0;
    const double st = res.s_perp + res.t_perp;
    const double kappa = glm::dot(F - L, axis) / st;
    const double rc = r * res.cos_perp;
    const double e_perp = R * I * rc / ((1.0 + kappa * kappa) * st * (rc * st + 2.0 * res.s_perp * res.t_perp));
    return e_perp * facing;
}

double cylinder_irradiance_exact(glm::dvec3 F, glm::dvec3 L, double I, glm::dvec3 C, glm::dvec3 axis, double r,
                                 double h, double R) {
    return cylinder_irradiance_exact_at(F, {0.0, 1.0, 0.0}, L, I, C, axis, r, h, R);
}

double cylinder_irradiance_exact_at(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C, glm::dvec3 axis,
                                    double r, double h, double R) {
    if (!(L.y > 0.0)) return 0.0;  // light at or under the floor
    return cylinder_irradiance_receiver(F, N, L, I, C, axis, r, h, R);
}

double cylinder_irradiance_sized(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho, glm::dvec3 C,
                                 glm::dvec3 axis, double r, double h, double R) {
    if (!(rho > 0.0)) return cylinder_irradiance_exact_at(F, N, L, I, C, axis, r, h, R);
    constexpr double kInfinite = 1e30;  // the infinite cylinder: no rim cuts a sample
    const CylinderReflection s0 = cylinder_reflection_point(F, L, C, axis, r, kInfinite);
    const bool centered = s0.s_perp > 0.0;  // the center's light has a reflection point
    const glm::dvec3 w = glm::normalize((centered ? s0.S : C) - L);
    const glm::dvec3 helper = std::abs(w.x) < 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 e1 = glm::normalize(glm::cross(w, helper)), e2 = glm::cross(w, e1);
    const double ring = std::sqrt(2.0 / 3.0);
    const double Sa0 = glm::dot(s0.S - C, axis);
    // Without the center's reflection point there is no S_a to fit about (past the silhouette,
    // where the field is ~0): the rims are then sampled, the 7 points on the finite cylinder.
    const double hs = centered ? kInfinite : h;
    double field = 0.25 * cylinder_irradiance_exact_at(F, N, L, I, C, axis, r, hs, R);
    double g1 = 0.0, g2 = 0.0;  // the gradient of S_a over the unit disc: sum of S_a p / sum of p p^T (= 2)
    for (int k = 0; k < 6; ++k) {
        const double c = std::cos(k * kPi / 3.0), s = std::sin(k * kPi / 3.0);
        const glm::dvec3 x = L + rho * ring * (c * e1 + s * e2);
        field += 0.125 * cylinder_irradiance_exact_at(F, N, x, I, C, axis, r, hs, R);
        const CylinderReflection sk = cylinder_reflection_point(F, x, C, axis, r, kInfinite);
        // A sample with no reflection (past the silhouette, where the field is ~0) adds nothing.
        const double d = sk.s_perp > 0.0 ? glm::dot(sk.S - C, axis) - Sa0 : 0.0;
        g1 += 0.5 * d * ring * c, g2 += 0.5 * d * ring * s;
    }
    if (!centered || !(field > 0.0)) return field;
    const double g = std::sqrt(g1 * g1 + g2 * g2);
    // Signed distances (in disc radii) of the center from the rims' lines, > 0 on the surface.
    const double top = 0.5 * h - Sa0, bottom = Sa0 + 0.5 * h;
    const double share = g > 0.0 ? std::max(halfplane_disc_fraction(top / g, 1.0) + halfplane_disc_fraction(bottom / g, 1.0) - 1.0, 0.0)
                                 : (top >= 0.0 && bottom >= 0.0 ? 1.0 : 0.0);
    return field * share;
}

}  // namespace srefl::ref
