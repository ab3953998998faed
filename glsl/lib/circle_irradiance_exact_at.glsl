// srefl_circle_irradiance_exact_at: E at a receiver reflected by a mirror disc, exact
// (docs/physics.md, "Circle" and "Any receiver").
//   F  the receiver point, N its unit normal (its front side; the floor: (0, 1, 0))
//   L  the light, I its intensity [W/sr]
//   P  the disc's center, n its unit normal, r its radius, R its reflectance in [0, 1]
// Returns R I max(N.(L' - F), 0)/|L' - F|^3 [W/m^2] inside the aperture (srefl_disc_coverage:
// F on the light's side of the disc's plane, F -> L' crossing it within r, at or above the
// floor), else 0. Any disc orientation, any receiver.
// Twin: srefl::ref::circle_irradiance_exact_at.
// Error: float32 <= 2.0e-7 rel-L1 (8192 receivers of any normal in [-3, 3] x [0, 3] x [-3, 3] a
//   scene, a horizontal disc with the light below and offset, one tilted 30 deg, |L - P| ~ 1); model
//   0 (exact); measured by HeaderErrors_GL.circle_irradiance_exact_at
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_CIRCLE_IRRADIANCE_EXACT_AT
#define SREFL_CIRCLE_IRRADIANCE_EXACT_AT
#include "lib/disc_coverage.glsl"
#include "lib/point_irradiance_at.glsl"
float srefl_circle_irradiance_exact_at(vec3 F, vec3 N, vec3 L, float I, vec3 P, vec3 n, float r, float R) {
    return R * srefl_disc_coverage(F, L, P, n, r)
             * srefl_point_irradiance_at(F, N, srefl_mirror_virtual_light(L, P, n), I);
}
#endif
