// srefl_sphere_irradiance_paper_sized: E at a receiver from a light with a size reflected by a
// mirror sphere, by the paper's model (its tangency disc as a flat mirror, as
// srefl_sphere_irradiance_paper_at) with the disc's closed form for the light's size
// (srefl_circle_irradiance_sized on that disc; docs/physics.md "Lights with a size").
//   F  the receiver point, N its unit normal (the floor: (0, 1, 0))
//   L  the light's center, outside the sphere, I its intensity [W/sr], rho its radius (0: a point)
//   C  the sphere's center, r its radius, R its reflectance in [0, 1]
// Returns E [W/m^2]. Its error is the paper model's (srefl_sphere_irradiance_paper_at) plus the
// disc closed form's on the tangency disc (its header's table). It does not test F inside the
// sphere (a caller that can put receivers there tests that first).
// Twin: srefl::ref::sphere_irradiance_paper_sized (host/reference/sized_light.hpp).
// Error: float32 <= 2.5e-6 rel-L1 (64^2 floor maps over the lit part of [-6, 6]^2, light below and
//   beside, rho/|L - C| 0.01 to 0.3); model <= 2.6 rel-L1 (against the exact sphere's rule in
//   double, 32^2 maps, the same cases: the paper's model);
//   measured by HeaderErrors_GL.sphere_irradiance_paper_sized
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_SPHERE_IRRADIANCE_PAPER_SIZED
#define SREFL_SPHERE_IRRADIANCE_PAPER_SIZED
#include "lib/sphere_tangency.glsl"
#include "lib/circle_irradiance_sized.glsl"
float srefl_sphere_irradiance_paper_sized(vec3 F, vec3 N, vec3 L, float I, float rho, vec3 C, float r, float R) {
    vec4 t = srefl_sphere_tangency(L, C, r);
    return srefl_circle_irradiance_sized(F, N, L, I, rho, t.xyz, normalize(L - C), t.w, R);
}
#endif
