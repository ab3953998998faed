// srefl_cylinder_irradiance_exact_at: E at a receiver reflected by the outer side surface of a
// mirror cylinder, exact (docs/physics.md "Cylinder", "Any receiver").
//   F     the receiver point, N its unit normal (its front side; the floor: (0, 1, 0))
//   L     the light, I its intensity [W/sr]
//   C     the center of the axis, axis its unit direction, r the radius, h the height (h/2 to
//         either side of C) [scene units]; R the reflectance in [0, 1]
// Returns E [W/m^2]; 0 (never NaN) where there is no reflection: no point of the
// cross-section seen from both L_perp and F_perp, the reflection point off the finite surface
// (|S_a| > h/2), the light at or under the floor, or S behind the receiver (N.(S - F) <= 0).
//
// Method. The normal at S has no axial part, so the parts perpendicular to the axis obey the 2-D
// law of reflection on the cross-section of radius r: srefl_alhazen_reflection_normal (the sphere's
// solver), then the axial unfolding S_a = L_a + (F_a - L_a) s_perp/(s_perp + t_perp). With
// kappa = (F_a - L_a)/(s_perp + t_perp) and the in-plane incidence cosine c:
// E_perp = R I r c/((1 + kappa^2)(s_perp + t_perp)(r c (s_perp + t_perp) + 2 s_perp t_perp)),
// E = E_perp max(N.(S - F), 0)/t, written as a product so grazing incidence (c -> 0) gives 0, not 1/0.
// The formula matches a finite-difference Jacobian of the traced ray map to <= 1e-6 over 3000
// random configurations (tests/unit/test_cylinder_reference.cpp).
// C++ twin: srefl::ref::cylinder_irradiance_exact_at (host/reference/cylinder.hpp).
// Error: float32 <= 2.9e-7 rel-L1 (8192 receivers a scene, of any normal, in [-3, 3] x [0, 3] x
//   [-3, 3], the three cylinders of cylinder_irradiance_exact); model 0 (exact);
//   measured by HeaderErrors_GL.cylinder_irradiance_exact_at
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_CYLINDER_IRRADIANCE_EXACT_AT
#define SREFL_CYLINDER_IRRADIANCE_EXACT_AT
#include "lib/cylinder_reflection_point.glsl"
float srefl_cylinder_irradiance_exact_at(vec3 F, vec3 N, vec3 L, float I, vec3 C, vec3 axis, float r, float h, float R) {
    vec3 V = L - C, w = F - C;
    // S relative to C (a center at the origin adds no rounding), then its in-plane distances.
    vec4 S = srefl_cylinder_reflection_point(w, V, vec3(0.0), axis, r, h);  // (0, 0): none
    float La = dot(V, axis), Fa = dot(w, axis);
    vec3 Vp = V - La * axis, wp = w - Fa * axis;
    vec3 Sp = S.xyz - dot(S.xyz, axis) * axis;  // r m, m the surface's normal
    float sp = length(Vp - Sp);                 // s_perp
    float tp = length(wp - Sp);                 // t_perp
    float c = dot(Sp, Vp - Sp) / max(r * sp, 1e-30);  // m.(L_perp - S_perp)/s_perp
    float st = max(sp + tp, 1e-30);
    vec3 dF = S.xyz - w;  // S - F
    float t = length(dF);
    float kappa = (Fa - La) / st;
    float rc = r * c;
    float facing = dot(N, dF);  // N.(S - F); the floor's dF.y exactly for N = (0, 1, 0)
    float E = R * I * rc / ((1.0 + kappa * kappa) * st * (rc * st + 2.0 * sp * tp)) * facing / max(t, 1e-30);
    bool lit = L.y > 0.0 && S.w > 0.0 && c > 0.0 && facing > 0.0;
    return lit ? E : 0.0;
}
#endif
