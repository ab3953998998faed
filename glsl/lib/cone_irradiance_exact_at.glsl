// srefl_cone_irradiance_exact_at: E at a receiver reflected by the outer side surface of a mirror
// cone (a frustum), exact (docs/physics.md "Cones", "Any receiver").
//   F     the receiver point, N its unit normal (its front side; the floor: (0, 1, 0))
//   L     the light, I its intensity [W/sr]
//   C     the center of the axis, axis its unit direction, h the height; r0 the radius at
//         C - axis h/2, r1 at C + axis h/2 (>= 0, not both 0) [scene units]; R the reflectance
// Returns E [W/m^2]; 0 (never NaN) where there is no reflection (srefl_cone_reflection_point),
// the light at or under the floor, or S behind the receiver (N.(S - F) <= 0).
//
// Method. The reflection point S (srefl_cone_reflection_point), then the ray tube's spread: the
// principal curvatures at S are 0 along the generator (unit u1) and kappa = cos(beta)/r(S) across
// it, so the reflected wavefront's curvature is I/s + 2 cos_i kappa w w^T with
// |w|^2 = (1 - (v.u1)^2)/cos_i^2 (v the unit incident direction, cos_i = -v.n), and
// E_perp = R I cos_i / (p (p cos_i + 2 s t kappa (1 - (v.u1)^2))), s = |S - L|, t = |F - S|,
// p = s + t; E = E_perp max(N.(S - F), 0)/t. r0 = r1 is the cylinder's formula. Written as a
// product so that grazing incidence (cos_i -> 0) gives 0, not 1/0.
// C++ twin: srefl::ref::cone_irradiance_exact_at (host/reference/cone.hpp).
// Error: float32 <= 5.5e-7 rel-L1 (the maps of cone_irradiance_exact's cases, a tilted receiver's
//   normal); model 0 (exact); measured by HeaderErrors_GL.cone_irradiance_exact_at
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_CONE_IRRADIANCE_EXACT_AT
#define SREFL_CONE_IRRADIANCE_EXACT_AT
#include "lib/cone_reflection_point.glsl"
float srefl_cone_irradiance_exact_at(vec3 F, vec3 N, vec3 L, float I, vec3 C, vec3 axis, float r0, float r1, float h,
                                     float R) {
    vec4 S = srefl_cone_reflection_point(F, L, C, axis, r0, r1, h);
    vec3 w = S.xyz - C;
    vec3 q = w - dot(w, axis) * axis;
    float rs = length(q);
    float k = (r1 - r0) / h, cb = inversesqrt(1.0 + k * k);
    vec3 n = (q / max(rs, 1e-30) - k * axis) * cb;
    vec3 u1 = (axis + k * q / max(rs, 1e-30)) * cb;  // the generator's direction, h axis + (r1 - r0) u normalized
    vec3 dL = S.xyz - L, dF = S.xyz - F;
    float s = length(dL), t = length(dF);
    vec3 v = dL / max(s, 1e-30);
    float cos_i = -dot(v, n);
    float va = dot(v, u1);
    float p = s + t;
    float facing = dot(N, dF);  // N.(S - F)
    float E = R * I * cos_i / max(p * (p * cos_i + 2.0 * s * t * (cb / max(rs, 1e-30)) * max(1.0 - va * va, 0.0)), 1e-30) *
              facing / max(t, 1e-30);
    bool lit = L.y > 0.0 && S.w > 0.0 && cos_i > 0.0 && facing > 0.0;
    return lit ? E : 0.0;
}
#endif
