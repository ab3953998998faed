// srefl_cone_irradiance_exact: E(F) on the floor reflected by the outer side surface of a mirror
// cone (a frustum), exact (docs/physics.md "Cones"): srefl_cone_irradiance_exact_at with
// N = (0, 1, 0).
//   F     the floor point; L the light, I its intensity [W/sr]
//   C     the center of the axis, axis its unit direction, h the height; r0 the radius at
//         C - axis h/2, r1 at C + axis h/2 [scene units]; R the reflectance in [0, 1]
// Returns E [W/m^2]; 0 (never NaN) where there is no reflection.
// Float32 error against the double twin: tests/gl/test_cone_twins.cpp (docs/physics.md "Cones").
// C++ twin: srefl::ref::cone_irradiance_exact (host/reference/cone.hpp).
// Error: float32 <= 5.5e-7 rel-L1 (64^2 floor maps over [-4, 4]^2 of a can, a shade and an apex
//   cone, lights beside and below); model 0 (exact); measured by HeaderErrors_GL.cone_irradiance_exact
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_CONE_IRRADIANCE_EXACT
#define SREFL_CONE_IRRADIANCE_EXACT
#include "lib/cone_irradiance_exact_at.glsl"
float srefl_cone_irradiance_exact(vec3 F, vec3 L, float I, vec3 C, vec3 axis, float r0, float r1, float h, float R) {
    return srefl_cone_irradiance_exact_at(F, vec3(0.0, 1.0, 0.0), L, I, C, axis, r0, r1, h, R);
}
#endif
