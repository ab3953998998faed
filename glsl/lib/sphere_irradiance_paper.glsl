// srefl_sphere_irradiance_paper: E(F) of a mirror sphere on the floor by the paper's model (paper
// section III.B as docs/physics.md reads it): the tangency disc as a planar mirror. The floor's
// form of srefl_sphere_irradiance_paper_at (N = (0, 1, 0)), where the model is described.
//   F  the floor point; L the light, outside the sphere, I its intensity [W/sr]
//   C  the sphere's center, r its radius, R its reflectance in [0, 1]
// Returns R I cos(theta)/|F - L'|^2 [W/m^2] where F is lit through the tangency disc, else 0.
// Error: float32 <= 3.5e-7 rel-L1 (64^2 floor maps over the lit part of [-6, 6]^2, light below,
//   beside, and 0.1 r off the surface; r 0.5 to 0.6); model <= 2.6 rel-L1 (against the exact sphere,
//   64^2 maps over both lit parts, the same scenes: the paper's model);
//   measured by HeaderErrors_GL.sphere_irradiance_paper
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_SPHERE_IRRADIANCE_PAPER
#define SREFL_SPHERE_IRRADIANCE_PAPER
#include "lib/sphere_irradiance_paper_at.glsl"
float srefl_sphere_irradiance_paper(vec3 F, vec3 L, float I, vec3 C, float r, float R) {
    return srefl_sphere_irradiance_paper_at(F, vec3(0.0, 1.0, 0.0), L, I, C, r, R);
}
#endif
