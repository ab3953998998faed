// srefl_sphere_irradiance_exact_at: E at a receiver reflected by a mirror sphere, physically exact
// (docs/physics.md, "Physically exact": Alhazen's problem, then Coddington's equations; "Any
// receiver": E = E_perp max(N.(S - F), 0)/t).
//   F  the receiver point, N its unit normal (its front side; the floor: (0, 1, 0))
//   L  the light, I its intensity [W/sr]
//   C  the sphere's center, r its radius [scene units], R its reflectance in [0, 1]
// Returns E [W/m^2]; 0 (never NaN) where there is no reflection: F in the sphere's geometric
// shadow (phi >= acos(r/a) + acos(r/b)), F or L inside the sphere, the light at or under the
// floor, or the reflection point S behind the receiver (N.(S - F) <= 0; on the floor: S not above
// F). Nothing in the solver assumes F on the floor: the plane of L, C, F, the visibility half-angles
// and the shadow test are the receiver's; the floor enters only through L.y > 0.
// |F - C| = 1e3 r works (E ~ 1/rho^3 there).
//
// Method. In the plane of L, C, F: C at the origin, L = (a, 0), F = b (cos phi, sin phi),
// S = r m, m = (cos alpha, sin alpha). The law of reflection as equal tangents of the angles to
// the normal, divided by a b, is a trig-free polynomial in m:
//   g(alpha) = sin(2 alpha - phi) - (r/b) sin(alpha) + (r/a) sin(phi - alpha) = 0.
// Start at the middle of the arc of S seen from both L and F (alpha in
// [max(0, phi - acos(r/b)), min(phi, acos(r/a))]), then SREFL_SPHERE_IRRADIANCE_EXACT_STEPS
// Halley steps, each rotating m by delta as normalize((1 - delta^2/3) m + delta m_perp), a
// rotation exact to O(delta^5). No trigonometry, no branches in the loop. The in-plane solver is
// srefl_alhazen_reflection_normal (shared with other round mirrors), which takes its step count from
// SREFL_SPHERE_IRRADIANCE_EXACT_STEPS when that is defined.
// Error (float32, against the double reference's Illinois root, host/reference/sphere.cpp,
// over 1000 random scenes with the light down to 1.01 r from the sphere and F out to 1e3 r;
// test SphereExactFloat32 in tests/unit/test_sphere_reference.cpp): rel-L1 of E, 2 steps:
// <= 2.4e-6 per scene, 2.5e-7 pooled, 1.7e-7 over 64x64 maps (the float32 floor; 3 steps give
// the same); 1 step: 5.9e-3 per scene. Newton instead of Halley needs 3 steps for the same.
// Through Mesa llvmpipe, a 256x256 map (light (0.3, 0.8, 0.1), r = 0.5 at (0, 2, 0)) matches the
// double reference to 7.3e-8 rel-L1. Cost: each step ~40 flops, one division, one inversesqrt.
// Twin: srefl::ref::sphere_irradiance_exact_at. SREFL_SPHERE_IRRADIANCE_EXACT_STEPS keeps the floor
// form's name: one option for both.
// Error: float32 <= 5.0e-7 rel-L1 (8192 receivers a scene, of any normal, in [-3, 3] x [0, 3] x
//   [-3, 3], outside the sphere, light below, beside, and 0.1 r off the surface; r 0.5 to 0.6);
//   model 0 (exact); measured by HeaderErrors_GL.sphere_irradiance_exact_at
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_SPHERE_IRRADIANCE_EXACT_AT
#define SREFL_SPHERE_IRRADIANCE_EXACT_AT
#ifndef SREFL_SPHERE_IRRADIANCE_EXACT_STEPS
#define SREFL_SPHERE_IRRADIANCE_EXACT_STEPS 2
#endif
#include "lib/alhazen_reflection_normal.glsl"
float srefl_sphere_irradiance_exact_at(vec3 F, vec3 N, vec3 L, float I, vec3 C, float r, float R) {
    vec3 V = L - C, w = F - C;
    float a = length(V);
    vec3 ex = V / a;
    float fx = dot(w, ex);
    vec3 e = w - fx * ex;
    float fy = length(e);
    vec3 ey = e * inversesqrt(max(fy * fy, 1e-30));  // fy = 0: on the axis, alpha = 0, unused
    vec2 m = srefl_alhazen_reflection_normal(a, vec2(fx, fy), r);  // (0, 0): no reflection
    bool lit = L.y > 0.0 && dot(m, m) > 0.0;
    // Coddington (docs/physics.md), s = |S - L|, t = |F - S|, cos_i = m.(L - S)/s:
    // s_t = s r cos_i/(r cos_i + 2s), s_s = s r/(r + 2 s cos_i), both -> 0 (not 1/0) as cos_i -> 0.
    float s = length(vec2(a - r * m.x, -r * m.y));
    float t = length(vec2(fx - r * m.x, fy - r * m.y));
    float cos_i = (a * m.x - r) / s;
    // N.(S - F); with N = (0, 1, 0) the dots are ex.y, ey.y and w.y exactly (the floor form bit for bit)
    float down = r * (m.x * dot(N, ex) + m.y * dot(N, ey)) - dot(N, w);
    float kt = r * cos_i + 2.0 * s, ks = r + 2.0 * s * cos_i;
    float st = s * r * cos_i / kt, ss = s * r / ks;
    // E_perp = R I s_t s_s/(s^2 (s_t + t)(s_s + t)), s_t s_s/s^2 = r^2 cos_i/(kt ks); E = E_perp down/t
    float E = R * I * r * r * cos_i / (kt * ks * (st + t) * (ss + t)) * down / t;
    return lit && cos_i > 0.0 && down > 0.0 ? E : 0.0;
}
#endif
