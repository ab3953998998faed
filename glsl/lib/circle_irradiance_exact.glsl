// srefl_circle_irradiance_exact: E(F) reflected by a mirror disc, exact (docs/physics.md, "Circle").
//   F  the floor point; L the light, I its intensity [W/sr]
//   P  the disc's center, n its unit normal, r its radius, R its reflectance in [0, 1]
// Returns R I cos(theta)/|F - L'|^2 [W/m^2] inside the aperture, else 0. Any disc orientation.
// The floor's form of srefl_circle_irradiance_exact_at (N = (0, 1, 0)).
// Error: float32 <= 1.5e-7 rel-L1 (64^2 floor maps over the lit patch and a tenth around, a
//   horizontal disc with the light below and offset, one tilted 30 deg, |L - P| ~ 1); model 0
//   (exact); measured by HeaderErrors_GL.circle_irradiance_exact
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_CIRCLE_IRRADIANCE_EXACT
#define SREFL_CIRCLE_IRRADIANCE_EXACT
#include "lib/circle_irradiance_exact_at.glsl"
float srefl_circle_irradiance_exact(vec3 F, vec3 L, float I, vec3 P, vec3 n, float r, float R) {
    return srefl_circle_irradiance_exact_at(F, vec3(0.0, 1.0, 0.0), L, I, P, n, r, R);
}
#endif
