// srefl_sphere_irradiance_paper_at: E at a receiver from a mirror sphere by the paper's model
// (paper section III.B as docs/physics.md reads it): the tangency disc as a planar mirror.
//   F  the receiver point, N its unit normal (its front side; the floor: (0, 1, 0))
//   L  the light, outside the sphere, I its intensity [W/sr]
//   C  the sphere's center, r its radius, R its reflectance in [0, 1]
// Returns R I max(N.(L' - F), 0)/|L' - F|^3 [W/m^2] where F is lit through the tangency disc (center Ct,
// unit normal V/D, radius rt; L' = L mirrored in its plane), else 0. An approximation of
// srefl_sphere_irradiance_exact: a bounded patch where the exact reflection has none, at the
// brightness of a flat mirror.
// Off the floor the model is the same flat mirror (the tangency disc) seen from any receiver: its
// aperture test holds anywhere, and only the cosine is the receiver's (docs/physics.md, "Any
// receiver"). It does not test F inside the sphere (the tangency disc lies inside it): a caller
// that can put receivers there tests that first (srefl probe does). Twin:
// srefl::ref::sphere_irradiance_paper_at.
// Error: float32 <= 5.3e-7 rel-L1 (8192 receivers a scene, of any normal, in [-3, 3] x [0, 3] x
//   [-3, 3], outside the sphere, light below, beside, and 0.1 r off the surface; r 0.5 to 0.6);
//   model <= 1.9 rel-L1 (against the exact sphere on the same receivers: the paper's model);
//   measured by HeaderErrors_GL.sphere_irradiance_paper_at
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_SPHERE_IRRADIANCE_PAPER_AT
#define SREFL_SPHERE_IRRADIANCE_PAPER_AT
#include "lib/sphere_tangency.glsl"
#include "lib/disc_coverage.glsl"
#include "lib/mirror_virtual_light.glsl"
#include "lib/point_irradiance_at.glsl"
float srefl_sphere_irradiance_paper_at(vec3 F, vec3 N, vec3 L, float I, vec3 C, float r, float R) {
    vec4 t = srefl_sphere_tangency(L, C, r);
    vec3 n = normalize(L - C);
    return R * srefl_disc_coverage(F, L, t.xyz, n, t.w)
             * srefl_point_irradiance_at(F, N, srefl_mirror_virtual_light(L, t.xyz, n), I);
}
#endif
