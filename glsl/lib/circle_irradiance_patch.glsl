// srefl_circle_irradiance_patch: E(F) of a horizontal mirror disc from its characteristic points,
// computed once per light and disc (a frame, on the host or in a vertex shader) rather than per
// fragment: the paper's point. Per fragment, one squared-distance test and one point source.
//   F     the floor point
//   spot  (xs, zs, r1) = srefl_circle_patch_paper(L, P, r), the patch circle (eq. 2-3)
//   Lv    srefl_mirror_virtual_light(L, P, n), the virtual light
//   RI    R I, reflectance times the light's intensity [W/sr]
// Returns R I cos(theta)/|F - L'|^2 [W/m^2] inside the patch circle, else 0 (also for the
// sentinel r1 < 0: no reflection reaches the floor).
// Error: float32 <= 1.6e-7 rel-L1 (64^2 floor maps over the lit patch and a tenth around, the
//   characteristic points from the host in double, the light 0.05 d to 0.95 d under the disc); model
//   0 (exact for a horizontal disc); measured by HeaderErrors_GL.circle_irradiance_patch
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_CIRCLE_IRRADIANCE_PATCH
#define SREFL_CIRCLE_IRRADIANCE_PATCH
#include "lib/point_irradiance.glsl"
float srefl_circle_irradiance_patch(vec3 F, vec3 spot, vec3 Lv, float RI) {
    vec2 q = F.xz - spot.xy;
    return (dot(q, q) <= spot.z * spot.z && spot.z > 0.0) ? srefl_point_irradiance(F, Lv, RI) : 0.0;
}
#endif
