// srefl_sphere_irradiance_exact: E(F) reflected by a mirror sphere onto the floor, physically
// exact (docs/physics.md, "Physically exact"): the floor's form of srefl_sphere_irradiance_exact_at
// (N = (0, 1, 0)), where the method, its error and its preconditions are described.
//   F  the floor point; L the light, I its intensity [W/sr]
//   C  the sphere's center, r its radius [scene units], R its reflectance in [0, 1]
// Returns E [W/m^2]; 0 (never NaN) where there is no reflection or S is not above F.
// Option: SREFL_SPHERE_IRRADIANCE_EXACT_STEPS, the Halley steps (default 2).
// Error: float32 <= 3.3e-7 rel-L1 (64^2 floor maps over the lit part of [-6, 6]^2, light below,
//   beside, and 0.1 r off the surface; r 0.5 to 0.6); model 0 (exact);
//   measured by HeaderErrors_GL.sphere_irradiance_exact
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_SPHERE_IRRADIANCE_EXACT
#define SREFL_SPHERE_IRRADIANCE_EXACT
#include "lib/sphere_irradiance_exact_at.glsl"
float srefl_sphere_irradiance_exact(vec3 F, vec3 L, float I, vec3 C, float r, float R) {
    return srefl_sphere_irradiance_exact_at(F, vec3(0.0, 1.0, 0.0), L, I, C, r, R);
}
#endif
