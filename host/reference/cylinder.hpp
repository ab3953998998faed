// Double-precision reference for the mirror cylinder: the outer side surface of a right circular
// cylinder, unit axis `axis` through C, radius r, reaching h/2 to either side of C (docs/physics.md
// "Cylinder"). The function with a GLSL twin in glsl/lib/ (srefl_<name>) takes the same
// parameters in the same order. Precondition: the light is outside the cylinder (scene loading
// rejects a light within r of the axis and within its height).
#pragma once
#include <glm/vec3.hpp>

namespace srefl::ref {

// The exact reflection point for receiver point F (docs/physics.md "Cylinder"). The normal at S
// has no axial part, so the perpendicular parts L_perp -> S_perp -> F_perp obey the 2-D law of
// reflection on the circle of radius r: the sphere's in-plane solver (alhazen_reflection_point_relative
// of sphere.hpp), then the axial unfolding S_a = L_a + (F_a - L_a) s_perp/(s_perp + t_perp).
// found = false where there is none: no point of the circle seen from both L_perp and F_perp, or
// |S_a| > h/2 (the reflection point is off the finite cylinder).
struct CylinderReflection {
    bool found;
    glm::dvec3 S;
    double s_perp, t_perp;  // |S_perp - L_perp|, |F_perp - S_perp|
    double cos_perp;        // the in-plane cosine of incidence, m.(L_perp - S_perp)/s_perp
};
CylinderReflection cylinder_reflection_point(glm::dvec3 F, glm::dvec3 L, glm::dvec3 C, glm::dvec3 axis, double r,
                                             double h);

// E(F) [W/m^2] on a receiver at F with unit normal N (front side N), exact:
// kappa = (F_a - L_a)/(s_perp + t_perp),
// E_perp = R I r cos_perp / ((1 + kappa^2)(s_perp + t_perp)(r cos_perp (s_perp + t_perp) + 2 s_perp t_perp)),
// E = E_perp max(N.(S - F), 0)/t with t = |F - S| (docs/physics.md "Cylinder", written as a
// product so grazing incidence, cos_perp -> 0, gives 0 rather than 1/0). Checked against a
// finite-difference Jacobian of the traced ray map (tests/unit/test_cylinder_reference.cpp).
// 0 where there is no reflection. (The floor has no part in it: any receiver, any light.)
double cylinder_irradiance_receiver(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C, glm::dvec3 axis,
                                    double r, double h, double R);

// E at the receiver (F, unit normal N): cylinder_irradiance_receiver, and 0 where the light is at
// or under the floor (L.y <= 0), as every object's; the twin of srefl_cylinder_irradiance_exact_at.
double cylinder_irradiance_exact_at(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C, glm::dvec3 axis,
                                    double r, double h, double R);

// E at the receiver (F, N) from a light of radius rho (docs/physics.md "Cylinder", "Lights with a
// size"); the twin of srefl_cylinder_irradiance_sized. The light seen from the mirror is a disc of
// radius rho about L, facing the reflection point S0 of its center on the infinite cylinder.
// Two parts, each where its edge is:
//   the field: the infinite cylinder's point formula (smooth; it falls to 0 continuously at the
//     silhouette, where incidence grazes) by the disc's 7-point rule of degree 5 (the center
//     weight 1/4, six points at sqrt(2/3) rho weight 1/8 each, intensity I at each);
//   the rims: the axial coordinate S_a of the reflection point, fitted linearly over the disc from
//     the same 7 points (least squares), cuts it at S_a = +-h/2 by two lines, so the share of the
//     disc on the surface is the strip's, max(f(top) + f(bottom) - 1, 0) with f =
//     halfplane_disc_fraction (exact for a linear S_a; the sharp edge is never sampled).
// E = field x share. rho = 0 gives cylinder_irradiance_exact_at. Its error against the exact
// integral: tests/unit/test_cylinder_sized.cpp (the table in docs/physics.md).
double cylinder_irradiance_sized(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho, glm::dvec3 C,
                                 glm::dvec3 axis, double r, double h, double R);

// E(F) on the floor (N = (0, 1, 0)): the twin of srefl_cylinder_irradiance_exact; 0 also where the
// light is at or under the floor (L.y <= 0). cylinder_irradiance_exact_at with N = (0, 1, 0).
double cylinder_irradiance_exact(glm::dvec3 F, glm::dvec3 L, double I, glm::dvec3 C, glm::dvec3 axis, double r,
                                 double h, double R);

}  // namespace srefl::ref
