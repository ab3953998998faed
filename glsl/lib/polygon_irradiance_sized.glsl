// srefl_polygon_irradiance_sized: E at a receiver from a light with a size, reflected by a flat
// convex mirror polygon (docs/physics.md, "Lights with a size", "Polygon" and "Any receiver").
//   F  the receiver point, N its unit normal (the floor: (0, 1, 0))
//   L  the light's center, I its intensity [W/sr], rho its radius (0: a point)
//   P  a point of the polygon's plane (its centroid), n the plane's unit normal (either side)
//   V  the vertices in order (either winding) in V[0..count).xyz, .w unused (as srefl_polygon_coverage)
//   count 3 to 16; R the reflectance in [0, 1]
// Returns [W/m^2] the point formula at L' times the fraction of the cone to the virtual sphere
// that passes the aperture: the trace about Q0 (as srefl_circle_irradiance_sized: the circle of
// the ellipse's support towards each edge's normal) loses, edge by edge, the part beyond the
// edge's line (srefl_halfplane_disc_fraction); the losses are summed. Exact where the trace meets
// one edge at a time; near a corner the overlap of two losses is counted twice. One loop over the
// edges, no trigonometry unless the trace straddles an edge. Pass positions relative to P.
// Twin: srefl::ref::polygon_irradiance_sized (host/reference/sized_light.hpp). Error against the
// exact cone integral, tests/unit/test_sized_light_closed.cpp:
// (SizedLightClosed.PolygonErrorTable: rel-L1 along a line across the patch against
// polygon_irradiance_sized_cone / max |error| over the peak):
//   rho/|L - P|          1e-3            1e-2            0.03            0.1             0.3
//   square, horizontal   4.0e-8/2.4e-5   4.1e-6/2.4e-4   3.6e-5/7.2e-4   4.0e-4/2.4e-3   4.3e-3/1.5e-2
//   triangle, tilted     6.4e-8/4.6e-5   6.3e-6/4.5e-4   5.7e-5/1.4e-3   6.4e-4/4.7e-3   5.7e-3/1.4e-2
// Past 1e-3 for the same reasons as the disc (the cosine over the cone, the trace's shift).
// Over a whole floor map the corners dominate (the line above misses them): within a trace's size
// of a vertex the losses overlap and the clamped fraction reads 0 where the true one is the
// corner's share (tests/gl/test_floor_sized_polygons.cpp, rel-L1 over a map: square 3.4e-5 at
// rho/D = 0.01, 3.4e-3 at 0.1; hexagon tilted 1.5e-3 at 0.03, 1.7e-2 at 0.1, 1.5e-1 at 0.3).
#ifndef SREFL_POLYGON_IRRADIANCE_SIZED
#define SREFL_POLYGON_IRRADIANCE_SIZED
#include "lib/halfplane_disc_fraction.glsl"
#include "lib/polygon_orientation.glsl"
#include "lib/mirror_virtual_light.glsl"
float srefl_polygon_irradiance_sized(vec3 F, vec3 N, vec3 L, float I, float rho, vec3 P, vec3 n, vec4 V[16], int count, float R) {
    float a = dot(L - P, n);
    float b = dot(F - P, n);
    vec3 v = srefl_mirror_virtual_light(L, P, n) - F;
    float d2 = dot(v, v);
    float c = dot(N, v);
    if (a * b <= 0.0 || L.y <= 0.0 || c <= 0.0) return 0.0;
    float s = b / (a + b);
    vec3 q = (F - P) + s * v;  // Q0 - P, in the plane
    if (q.y + P.y < 0.0) return 0.0;
    float vn = dot(v, n);
    vec3 vt = v - vn * n;
    float k = s * rho * inversesqrt(max(1e-30, 1.0 - rho * rho / d2));
    float orientation = srefl_polygon_orientation(P, n, V, count);
    float lost = 0.0;
    for (int i = 0; i < 16; ++i) {
        if (i >= count) break;
        int j = i + 1 == count ? 0 : i + 1;
        vec3 m = orientation * cross(n, V[j].xyz - V[i].xyz);  // inward, |edge| long
        float inv_len = inversesqrt(dot(m, m));
        float t = dot(m, q - (V[i].xyz - P)) * inv_len;
        float mvt = dot(m, vt) * inv_len;
        float h = k * sqrt(1.0 + mvt * mvt / (vn * vn));
        lost += 1.0 - srefl_halfplane_disc_fraction(t, h);
    }
    float fraction = max(0.0, 1.0 - lost);
    return R * I * c / (d2 * sqrt(d2)) * fraction;
}
#endif
