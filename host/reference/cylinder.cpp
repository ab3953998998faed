#include "reference/cylinder.hpp"

#include "reference/sphere.hpp"

#include <glm/geometric.hpp>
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

}  // namespace srefl::ref
