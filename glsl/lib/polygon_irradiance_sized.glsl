// srefl_polygon_irradiance_sized: E at a receiver from a light with a size, reflected by a flat
// convex mirror polygon (docs/physics.md, "Lights with a size", "Polygon" and "Any receiver").
//   F  the receiver point, N its unit normal (the floor: (0, 1, 0))
//   L  the light's center, I its intensity [W/sr], rho its radius (0: a point)
//   P  a point of the polygon's plane (its centroid), n the plane's unit normal (either side)
//   V  the vertices in order (either winding) in V[0..count).xyz, .w unused (as srefl_polygon_coverage)
//   count 3 to 16; R the reflectance in [0, 1]
// Returns [W/m^2] the point formula at L' times the fraction of the cone to the light's mirror
// image that passes the aperture: the share of the cone's trace on the plane that lies inside the
// outline. The trace is the ellipse about Q0 of semi-axes k across v_t and k |v|/|v.n| along it
// (as for a disc mirror: k = s rho/sqrt(1 - rho^2/|v|^2), v = L' - F, v_t its in-plane
// part), whose support towards an edge's inward normal u is h = k sqrt(1 + (u.v_t)^2/(v.n)^2).
// Q0's distance t inside each edge sorts the cases: one edge with t <= -h gives 0; none with
// |t| < h gives 1; one such edge gives its half-plane's share (srefl_halfplane_disc_fraction(t, h):
// exact, the ellipse against a line is a disc of radius h), all without trigonometry. Where two
// edges or more cross the trace (within a trace's size of a corner, or a sliver), the ellipse is
// taken to the unit disc by the affine map that shrinks v_t's direction by |v.n|/|v| and all by
// 1/k: lines stay lines, the outline stays convex, areas keep their ratio, and
// srefl_disc_polygon_overlap gives the share exactly (the clipped edges' triangles and the arcs'
// sectors, trig-free). Pass positions relative to P.
// Twin: srefl::ref::polygon_irradiance_sized (host/reference/sized_light.hpp). Error against the
// exact cone integral, tests/unit/test_sized_light_closed.cpp
// (SizedLightClosed.PolygonErrorTable: rel-L1 along a line across the patch, and along one from
// its center out through a vertex's image, against polygon_irradiance_sized_cone / max |error|
// over the peak):
//   rho/|L - P|            1e-3            1e-2            0.03            0.1             0.3
//   square, horizontal     4.0e-8/2.4e-5   4.0e-6/2.4e-4   3.7e-5/7.3e-4   4.1e-4/2.4e-3   3.6e-3/7.3e-3
//   square, at a corner    3.6e-8/4.0e-5   3.3e-6/3.4e-4   3.0e-5/1.0e-3   3.3e-4/3.5e-3   3.1e-3/1.1e-2
//   triangle, tilted       6.3e-8/4.5e-5   6.4e-6/4.6e-4   5.7e-5/1.4e-3   6.4e-4/4.6e-3   5.7e-3/1.4e-2
//   triangle, at a corner  3.8e-8/5.9e-5   3.7e-6/6.0e-4   3.4e-5/1.8e-3   3.8e-4/5.6e-3   3.6e-3/1.4e-2
// (the per-edge losses summed, as before the outline clipped the trace: 1.1e-3/0.13 at a corner
// at 1e-2). What is left is the disc's (the cosine's variation over the cone, the trace's shift
// from Q0), growing as (rho/|L - P|)^2. Over a whole floor map (tests/gl/test_floor_sized_polygons.cpp,
// rel-L1): square 1.4e-6 at rho/D = 0.01, 4.0e-4 at 0.1, 6.7e-3 at 0.3; triangle tilted 4.2e-4 at 0.1; hexagon
// tilted 2.6e-5 at 0.03, 4.2e-4 at 0.1, 6.4e-3 at 0.3 (was 3.4e-5, 3.4e-3; 1.7e-3; 1.5e-3, 1.7e-2,
// 1.5e-1 with the losses summed).
#ifndef SREFL_POLYGON_IRRADIANCE_SIZED
#define SREFL_POLYGON_IRRADIANCE_SIZED
#include "lib/disc_polygon_overlap.glsl"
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
    int straddling = 0;
    for (int i = 0; i < 16; ++i) {
        if (i >= count) break;
        int j = i + 1 == count ? 0 : i + 1;
        vec3 m = orientation * cross(n, V[j].xyz - V[i].xyz);  // inward, |edge| long
        float inv_len = inversesqrt(dot(m, m));
        float t = dot(m, q - (V[i].xyz - P)) * inv_len;
        float mvt = dot(m, vt) * inv_len;
        float h = k * sqrt(1.0 + mvt * mvt / (vn * vn));
        if (t <= -h) return 0.0;
        if (abs(t) < h) ++straddling;
        lost += 1.0 - srefl_halfplane_disc_fraction(t, h);
    }
    float fraction = 1.0 - lost;  // exact while at most one edge crosses the trace
    if (straddling >= 2) {
        // The trace's ellipse (semi-axes k across v_t, k |v|/|v.n| along it) taken to the unit
        // disc: the polygon's image is convex, the area fraction the same.
        float vt_len = length(vt);
        vec3 e2 = vt_len > 1e-6 * sqrt(d2) ? vt / vt_len
                                          : normalize(cross(n, abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
        vec3 e1 = cross(n, e2);
        float sx = 1.0 / k, sy = abs(vn) * inversesqrt(d2) / k;
        vec2 W[16];
        for (int i = 0; i < 16; ++i) {
            if (i >= count) break;
            vec3 x = (V[i].xyz - P) - q;
            W[i] = vec2(dot(x, e1) * sx, dot(x, e2) * sy);
        }
        fraction = srefl_disc_polygon_overlap(W, count).x;
    }
    return fraction > 0.0 ? R * I * c / (d2 * sqrt(d2)) * fraction : 0.0;
}
#endif
