// srefl_polygon_light_visibility: the fraction of a light sphere seen from F that a blocking
// flat convex polygon leaves visible (a soft shadow of the direct light; docs/physics.md
// "Occlusion" and "Lights with a size").
//   F          the receiver point
//   L, rho     the light's center and radius (> 0)
//   P, n       a point of the polygon's plane (its centroid) and the plane's unit normal
//   V, count   the vertices (xyz) in order, either winding, 3 to 16
// The cone's trace on the plane (srefl_polygon_cone_trace, exact) is clipped by the polygon as in
// srefl_polygon_irradiance_sized (srefl_polygon_edge_cover, srefl_polygon_trace_share: one edge
// across it its half-plane, a corner within it the exact clip), the light's directions weighted
// by their solid angle per unit area, linear about the trace's center; returns 1 - the covered
// share. 1 where F and L are on the same side of the plane. Twin: srefl::ref::polygon_light_visibility.
// Measured (LightVisibility.PolygonErrorTable, a square of side 0.6 halfway, mean/max |error|
// along a line through an edge's middle; along the diagonal through a corner's shadow):
// rho/|L - F| 1e-2: 3.8e-6/7.9e-5; 7.2e-5/6.7e-4, 3e-2: 1.4e-4/1.8e-3; 3.1e-4/1.8e-3, 0.1:
// 1.1e-3/6.1e-3; 1.0e-3/5.0e-3 (the max at 1e-2 the quadrature grid's).
// Error: float32 <= 7.1e-6 abs (of the fraction, 64^2 maps over the shadow, the light 2 over the
//   floor, rho/|L - F| 0.01 to 0.3, a square of side 0.6 and a tilted triangle halfway); model <=
//   2.4e-1 abs (of the fraction against a quadrature over the light's directions, 20^2 maps and a
//   line of 61 points across each through the blocker's foot, the same cases, worst at 0.3);
//   measured by HeaderErrors_GL.polygon_light_visibility
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_POLYGON_LIGHT_VISIBILITY
#define SREFL_POLYGON_LIGHT_VISIBILITY
#include "lib/polygon_edge_cover.glsl"
float srefl_polygon_light_visibility(vec3 F, vec3 L, float rho, vec3 P, vec3 n, vec4 V[16], int count) {
    float a = dot(L - P, n), b = dot(F - P, n);
    if (a * b >= 0.0) return 1.0;
    mat3 e = srefl_polygon_cone_trace(F, L, rho, P, n);
    float lost, lone_t, lone_h;
    int straddling;
    vec3 lone_u;
    if (!srefl_polygon_edge_cover(e, vec3(0.0), vec3(0.0), P, n, V, count, lost, straddling, lone_t, lone_h, lone_u))
        return 1.0;
    // The light's directions weigh by their solid angle, |n.D|/|D|^3 per unit area of the plane
    // (D = X - F, n.D fixed), taken linear about the trace's center: gradient -3 D/|D|^2.
    vec3 D = e[0] - (F - P);
    vec3 g = (-3.0 / dot(D, D)) * D;
    return clamp(1.0 - srefl_polygon_trace_share(e, g, lost, straddling, lone_t, lone_h, lone_u, P, V, count), 0.0, 1.0);
}
#endif
