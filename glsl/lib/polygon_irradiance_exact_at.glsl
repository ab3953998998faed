// srefl_polygon_irradiance_exact_at: E at a receiver reflected by a flat convex mirror polygon, exact
// (docs/physics.md "Polygon", "Any receiver"): R I max(N.(L' - F), 0)/|L' - F|^3 where
// srefl_polygon_coverage, else 0.
//   F  the receiver point, N its unit normal (its front side; the floor: (0, 1, 0))
//   L  the light, I its intensity [W/sr]
//   P, n, V, count  the polygon as in srefl_polygon_coverage; R its reflectance in [0, 1]
// Returns E [W/m^2]. C++ twin: srefl::ref::polygon_irradiance_exact_at.
// Error: float32 <= 1.8e-7 rel-L1 (8192 receivers a scene, of any normal, in [-3, 3] x [0, 3] x
//   [-3, 3], the polygons of polygon_irradiance_exact); model 0 (exact);
//   measured by HeaderErrors_GL.polygon_irradiance_exact_at
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_POLYGON_IRRADIANCE_EXACT_AT
#define SREFL_POLYGON_IRRADIANCE_EXACT_AT
#include "lib/mirror_virtual_light.glsl"
#include "lib/point_irradiance_at.glsl"
#include "lib/polygon_coverage.glsl"
float srefl_polygon_irradiance_exact_at(vec3 F, vec3 N, vec3 L, float I, vec3 P, vec3 n, vec4 V[16], int count, float R) {
    float lit = srefl_polygon_coverage(F, L, P, n, V, count);
    return lit > 0.0 ? R * srefl_point_irradiance_at(F, N, srefl_mirror_virtual_light(L, P, n), I) : 0.0;
}
#endif
