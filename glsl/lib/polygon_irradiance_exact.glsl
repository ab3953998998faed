// srefl_polygon_irradiance_exact: E(F) reflected by a flat convex mirror polygon, exact
// (docs/physics.md "Polygon"): R I cos(theta)/|F - L'|^2 where srefl_polygon_coverage, else 0.
//   F  the floor point; L the light, I its intensity [W/sr]
//   P, n, V, count  the polygon as in srefl_polygon_coverage; R its reflectance in [0, 1]
// Returns E [W/m^2]. The floor's form of srefl_polygon_irradiance_exact_at (N = (0, 1, 0)).
// C++ twin: srefl::ref::polygon_irradiance_exact.
// Error: float32 <= 1.4e-7 rel-L1 (64^2 floor maps over the lit patch and a tenth around, a
//   square, a tilted triangle and a tilted hexagon, |L - P| ~ 1); model 0 (exact);
//   measured by HeaderErrors_GL.polygon_irradiance_exact
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_POLYGON_IRRADIANCE_EXACT
#define SREFL_POLYGON_IRRADIANCE_EXACT
#include "lib/polygon_irradiance_exact_at.glsl"
float srefl_polygon_irradiance_exact(vec3 F, vec3 L, float I, vec3 P, vec3 n, vec4 V[16], int count, float R) {
    return srefl_polygon_irradiance_exact_at(F, vec3(0.0, 1.0, 0.0), L, I, P, n, V, count, R);
}
#endif
