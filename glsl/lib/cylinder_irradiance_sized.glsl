// srefl_cylinder_irradiance_sized: E at a receiver reflected by the outer side surface of a
// mirror cylinder from a light of radius rho (a sphere of uniform radiance I/(pi rho^2));
// docs/physics.md "Cylinder", "Lights with a size".
//   F     the receiver point, N its unit normal (its front side; the floor: (0, 1, 0))
//   L     the light's center, I its intensity [W/sr], rho its radius [scene units]
//   C     the center of the axis, axis its unit direction, r the radius, h the height (h/2 to
//         either side of C) [scene units]; R the reflectance in [0, 1]
// Returns E [W/m^2], >= 0, never NaN; rho = 0 is srefl_cylinder_irradiance_exact_at.
//
// Method. Seen from the mirror the light is a disc of radius rho about L facing S0, the
// reflection point of its center on the infinite cylinder. The field and the rims are taken
// apart, each where its edge is:
//   the field: the infinite cylinder's point formula, smooth but for its kink at the silhouette
//     (grazing incidence, where it falls to 0 continuously), by the disc's 7-point rule of
//     degree 5 (the center weight 1/4, six points at sqrt(2/3) rho weight 1/8, intensity I each);
//   the rims: the axial coordinate S_a of the reflection point, fitted linearly over the disc
//     from the same 7 points (least squares), cuts the disc at S_a = +-h/2 along two lines, so
//     the share of the light on the finite surface is the strip's, max(f(top) + f(bottom) - 1, 0),
//     f = srefl_halfplane_disc_fraction: the sharp edge is integrated, never sampled.
// E = field x share. Where the center has no reflection point (past the silhouette; the field
// is ~0 there) the 7 points take the finite cylinder, the rims sampled.
// Cost: 13 in-plane solves (srefl_alhazen_reflection_normal) against the point form's 1.
// Model error: the flat disc through the light's center leaves out the sphere's depth and each
// point's own reflection point, a second-order term, so it grows as (rho/D)^2 (D = |L - C|).
// Whole GPU floor maps against the exact integral (FloorSizedCylinders_GL,
// tests/gl/test_floor_sized_cylinders.cpp, llvmpipe): rel-L1 4.7e-4 at rho/D = 0.03, 4.9e-2 at 0.3
// (vertical, beside; horizontal, below 4.5e-2). Over four configurations (vertical and horizontal,
// the light below and beside; CylinderSized.RealTimeFormAgainstTheExactIntegral, a floor lattice):
// worst 1.3e-3 up to 0.03, 1.4e-2 at 0.1, 1.3e-1 at 0.3 (vertical, below). The 2e-3 of the other
// kinds holds to rho/D = 0.03 only. Float32 error: the GPU's maps against the twin's, <= 5.2e-7 (the same test).
// Not modelled: a light that reaches under the floor (the center's L.y > 0 decides).
// C++ twin: srefl::ref::cylinder_irradiance_sized (host/reference/cylinder.hpp).
// Error: float32 <= 3.0e-7 rel-L1 (64^2 floor maps over the lit part of [-12, 12]^2, vertical
//   beside, horizontal below, oblique, rho/|L - C| 0.01 to 0.3); model <= 5.9e-2 rel-L1 (against the
//   light's surface integral at 16 x 32 nodes, 10^2 maps, vertical beside and horizontal below,
//   rho/|L - C| 0.01, 0.1, 0.3, worst at 0.3); measured by HeaderErrors_GL.cylinder_irradiance_sized
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_CYLINDER_IRRADIANCE_SIZED
#define SREFL_CYLINDER_IRRADIANCE_SIZED
#include "lib/cylinder_irradiance_exact_at.glsl"
#include "lib/cylinder_reflection_point.glsl"
#include "lib/constants.glsl"
#include "lib/halfplane_disc_fraction.glsl"
float srefl_cylinder_irradiance_sized(vec3 F, vec3 N, vec3 L, float I, float rho, vec3 C, vec3 axis, float r, float h,
                                      float R) {
    if (!(rho > 0.0)) return srefl_cylinder_irradiance_exact_at(F, N, L, I, C, axis, r, h, R);
    const float kInfinite = 1e30;  // the infinite cylinder: no rim cuts a sample
    vec4 s0 = srefl_cylinder_reflection_point(F, L, C, axis, r, kInfinite);
    bool centered = s0.w > 0.0;
    vec3 w = normalize((centered ? s0.xyz : C) - L);
    vec3 e1 = normalize(cross(w, abs(w.x) < 0.5 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
    vec3 e2 = cross(w, e1);
    float hs = centered ? kInfinite : h;
    float Sa0 = dot(s0.xyz - C, axis);
    float field = 0.25 * srefl_cylinder_irradiance_exact_at(F, N, L, I, C, axis, r, hs, R);
    vec2 g = vec2(0.0);  // the gradient of S_a over the unit disc: sum of S_a p over sum of p p^T (= 2)
    for (int k = 0; k < 6; ++k) {
        vec2 p = 0.81649658 * vec2(cos(SREFL_THIRD_PI * float(k)), sin(SREFL_THIRD_PI * float(k)));  // sqrt(2/3)
        vec3 x = L + rho * (p.x * e1 + p.y * e2);
        field += 0.125 * srefl_cylinder_irradiance_exact_at(F, N, x, I, C, axis, r, hs, R);
        vec4 sk = srefl_cylinder_reflection_point(F, x, C, axis, r, kInfinite);
        g += 0.5 * (sk.w > 0.0 ? dot(sk.xyz - C, axis) - Sa0 : 0.0) * p;  // none: past the silhouette
    }
    if (!centered || !(field > 0.0)) return field;
    float gl = length(g);
    float top = 0.5 * h - Sa0, bottom = Sa0 + 0.5 * h;  // > 0 on the surface
    float share = gl > 0.0 ? max(srefl_halfplane_disc_fraction(top / gl, 1.0) + srefl_halfplane_disc_fraction(bottom / gl, 1.0) - 1.0, 0.0)
                           : (top >= 0.0 && bottom >= 0.0 ? 1.0 : 0.0);
    return field * share;
}
#endif
