// srefl_circle_irradiance_paper_at: E at a receiver from a horizontal mirror disc by the paper's
// forward test (paper eq. 2-3; docs/physics.md, "Two ways to evaluate it per fragment", 1., and
// "Any receiver").
//   F  the receiver point, N its unit normal (its front side; the floor: (0, 1, 0))
//   L  the light, I its intensity [W/sr]
//   P  the disc's center, r its radius, R its reflectance in [0, 1]
// For a receiver off the floor the paper's construction is made on the horizontal plane through
// F: eq. 2-3 with heights measured from F.y (d' = P.y - F.y, yl' = L.y - F.y; h = d' - yl' is the
// disc's height over the light, as on the floor). The reflected cone cuts every horizontal plane
// under the disc in such a circle, so the test is exact for any F under the disc; F at or above
// the disc's plane is 0, as is a light at or under the floor. yl' < 0 (a receiver above the
// light) is allowed: the floor form's sentinel for it means "light under the floor", which here
// is tested on L.y itself. A light above the disc reflects upwards: the same construction
// mirrored (heights measured downwards from F.y) for F above the disc. Returns R I max(N.(L' - F), 0)/|L' - F|^3 [W/m^2]
// inside the circle, else 0. On the floor (F.y = 0) its arithmetic is the floor form's.
// Twin: srefl::ref::circle_irradiance_paper_at.
// Error: float32 <= 2.4e-7 rel-L1 (8192 receivers a scene, of any normal, in [-3, 3] x [0, 3] x
//   [-3, 3], horizontal disc, the light 0.05 d to 0.95 d under its plane); model 0 (exact for a
//   horizontal disc); measured by HeaderErrors_GL.circle_irradiance_paper_at
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_CIRCLE_IRRADIANCE_PAPER_AT
#define SREFL_CIRCLE_IRRADIANCE_PAPER_AT
#include "lib/mirror_virtual_light.glsl"
#include "lib/point_irradiance_at.glsl"
float srefl_circle_irradiance_paper_at(vec3 F, vec3 N, vec3 L, float I, vec3 P, float r, float R) {
    float up = L.y < P.y ? 1.0 : -1.0;  // a light above the disc: the construction mirrored
    float d = up * (P.y - F.y), yl = up * (L.y - F.y);
    float h = d - yl;  // docs/physics.md errata: eq. (4) and (5) disagree on the sign of h
    if (h <= 0.0 || L.y <= 0.0 || d <= 0.0) return 0.0;
    vec2 center = P.xz - d * (L.xz - P.xz) / h;  // eq. (2)
    float r1 = r * (2.0 * d - yl) / h;            // eq. (3)
    vec2 q = F.xz - center;
    return dot(q, q) <= r1 * r1 && r1 > 0.0
               ? srefl_point_irradiance_at(F, N, srefl_mirror_virtual_light(L, P, vec3(0.0, -1.0, 0.0)), R * I)
               : 0.0;
}
#endif
