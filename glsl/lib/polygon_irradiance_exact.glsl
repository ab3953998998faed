// srefl_polygon_irradiance_exact: E(F) reflected by a flat convex mirror polygon, exact
// (docs/physics.md "Polygon"): R I cos(theta)/|F - L'|^2 where srefl_polygon_coverage, else 0.
//   F  the floor point; L the light, I its intensity [W/sr]
//   P, n, V, count  the polygon as in srefl_polygon_coverage; R its reflectance in [0, 1]
// Returns E [W/m^2]. C++ twin: srefl::ref::polygon_irradiance_exact.
#ifndef SREFL_POLYGON_IRRADIANCE_EXACT
#define SREFL_POLYGON_IRRADIANCE_EXACT
#include "lib/mirror_virtual_light.glsl"
#include "lib/point_irradiance.glsl"
#include "lib/polygon_coverage.glsl"
float srefl_polygon_irradiance_exact(vec3 F, vec3 L, float I, vec3 P, vec3 n, vec4 V[16], int count, float R) {
    float lit = srefl_polygon_coverage(F, L, P, n, V, count);
    return lit > 0.0 ? R * srefl_point_irradiance(F, srefl_mirror_virtual_light(L, P, n), I) : 0.0;
}
#endif
