// srefl_circle_irradiance_exact: E(F) reflected by a mirror disc, exact (docs/physics.md, "Circle").
//   F  the floor point; L the light, I its intensity [W/sr]
//   P  the disc's center, n its unit normal, r its radius, R its reflectance in [0, 1]
// Returns R I cos(theta)/|F - L'|^2 [W/m^2] inside the aperture, else 0. Any disc orientation.
#ifndef SREFL_CIRCLE_IRRADIANCE_EXACT
#define SREFL_CIRCLE_IRRADIANCE_EXACT
#include "lib/disc_coverage.glsl"
#include "lib/point_irradiance.glsl"
float srefl_circle_irradiance_exact(vec3 F, vec3 L, float I, vec3 P, vec3 n, float r, float R) {
    return R * srefl_disc_coverage(F, L, P, n, r)
             * srefl_point_irradiance(F, srefl_mirror_virtual_light(L, P, n), I);
}
#endif
