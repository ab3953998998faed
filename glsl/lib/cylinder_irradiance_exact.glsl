// srefl_cylinder_irradiance_exact: E(F) reflected by the outer side surface of a mirror cylinder,
// exact (docs/physics.md "Cylinder").
//   F     the floor point; L the light, I its intensity [W/sr]
//   C     the center of the axis, axis its unit direction, r the radius, h the height (h/2 to
//         either side of C) [scene units]; R the reflectance in [0, 1]
// Returns E [W/m^2]; 0 (never NaN) where there is no reflection: no point of the
// cross-section seen from both L_perp and F_perp, the reflection point off the finite surface
// (|S_a| > h/2), the light at or under the floor, or S not above F.
//
// Method. The normal at S has no axial part, so the parts perpendicular to the axis obey the 2-D
// law of reflection on the cross-section of radius r: srefl_alhazen_reflection_normal (the sphere's
// solver), then the axial unfolding S_a = L_a + (F_a - L_a) s_perp/(s_perp + t_perp). With
// kappa = (F_a - L_a)/(s_perp + t_perp) and the in-plane incidence cosine c:
// E_perp = R I r c/((1 + kappa^2)(s_perp + t_perp)(r c (s_perp + t_perp) + 2 s_perp t_perp)),
// E = E_perp (S.y - F.y)/t, written as a product so grazing incidence (c -> 0) gives 0, not 1/0.
// The formula matches a finite-difference Jacobian of the traced ray map to <= 1e-6 over 3000
// random configurations (tests/unit/test_cylinder_reference.cpp). Float32 error against the
// double reference over 1200 random scenes (axes horizontal, vertical, oblique; a third with the
// light within 0.1-10 % of r of the surface; floor points out to 60 units), pooled rel-L1 (worst
// scene): 1 Halley step 2.1e-3 (9.2e-3), 2 steps 8.9e-7 (3.4e-6) and no lit/unlit flip, 3 steps
// 8.1e-7 (3.9e-6); never NaN (tests/gl/test_mirror_twins.cpp, CylinderSolverFloat32Steps).
// 2 steps, the default, reach the float32 floor.
// The floor's form of srefl_cylinder_irradiance_exact_at (N = (0, 1, 0)).
// C++ twin: srefl::ref::cylinder_irradiance_exact (host/reference/cylinder.hpp).
// Error: float32 <= 2.3e-7 rel-L1 (64^2 floor maps over the lit part of [-12, 12]^2, vertical
//   beside, horizontal below, oblique; r 0.4 to 0.5); model 0 (exact);
//   measured by HeaderErrors_GL.cylinder_irradiance_exact
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_CYLINDER_IRRADIANCE_EXACT
#define SREFL_CYLINDER_IRRADIANCE_EXACT
#include "lib/cylinder_irradiance_exact_at.glsl"
float srefl_cylinder_irradiance_exact(vec3 F, vec3 L, float I, vec3 C, vec3 axis, float r, float h, float R) {
    return srefl_cylinder_irradiance_exact_at(F, vec3(0.0, 1.0, 0.0), L, I, C, axis, r, h, R);
}
#endif
