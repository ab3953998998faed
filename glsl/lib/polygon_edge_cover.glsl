// The per-edge clipping of a cone's trace by a flat convex polygon, and its setup, written once for
// srefl_polygon_irradiance_sized, srefl_polygon_irradiance_filtered and
// srefl_polygon_light_visibility (docs/physics.md, "Lights with a size", "Polygon").
//   srefl_polygon_cone_trace: the trace of the cone from F to a ball beyond a plane, on the plane.
//     The ball (S, rho), the plane (P, n); srefl_cone_trace_ellipse's mat3(center, major, minor)
//     relative to P. A cone that reaches the plane's direction (rho within 1e-6 of |n.(S - F)|)
//     has no bounded trace: the ball as a point there.
//   srefl_polygon_mirror_lit: whether a receiver can see the light's mirror image through the plane.
//     The receiver (F, N), the light L: L and F on the plane's one side, L over the floor, L' in
//     front of N, Q0 = F + s v (s = b/(a + b), where F -> L' crosses the plane) over the floor.
//     Out: v = L' - F, a = n.(L - P), b = n.(F - P), e the trace to the image ball (L', rho).
//   srefl_polygon_edge_cover: a trace, blurred, against each edge of the polygon.
//     The trace e, blurred in quadrature by a uniform parallelogram of half-sides qx, qy on the
//     plane (0, 0: none): u an edge's inward unit normal, t the trace's center's distance inside
//     it, h = sqrt((u.major)^2 + (u.minor)^2 + ((u.qx)^2 + (u.qy)^2)/3) the blur's support
//     towards u. False where an edge has t <= -h (all of it outside; h = 0: a step); else lost =
//     the sum of 1 - srefl_halfplane_disc_fraction(t, h), straddling = the edges with |t| < h,
//     lone_t, lone_h, lone_u the last of them.
//   srefl_polygon_trace_share: the share of a trace inside the polygon under a linear weight.
//     The weight 1 + g.(X - X_c) about the trace's center, from srefl_polygon_edge_cover's results
//     (not outside): 1 without a straddling edge; one: its half-plane's share, the moment
//     (2/3)(1 - x^2)^(3/2)/pi along the edge's normal in the unit disc's frame ((u.major,
//     u.minor)/h, x = t/h) pulled by (g.major, g.minor); two or more (a corner within the trace, a
//     sliver): the affine map X_c + major z1 + minor z2 -> z takes the ellipse to the unit disc
//     (lines stay lines, the outline convex, areas keep their ratio) and srefl_disc_polygon_overlap
//     gives the share f and the moment m exactly, f + (g.major, g.minor).m. Not clamped.
//   P, n  a point of the polygon's plane (its centroid) and the plane's unit normal (either side)
//   V     the vertices in order (either winding) in V[0..count).xyz, .w unused; count 3 to 16
// Twins: srefl::ref::polygon_cone_trace, polygon_mirror_lit, polygon_edge_cover,
// polygon_trace_share (host/reference/polygon_edge_cover.hpp).
// Error: float32 <= 3.1e-4 of-scene (the trace's center; 2e4 floor receivers of a tilted plane,
//   lights 2 to 5 high, radii 1e-3 to 0.3 of the distance); model 0 (exact);
//   measured by HeaderErrors_GL.polygon_edge_cover
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_POLYGON_EDGE_COVER
#define SREFL_POLYGON_EDGE_COVER
#include "lib/cone_trace_ellipse.glsl"
#include "lib/disc_polygon_overlap.glsl"
#include "lib/halfplane_disc_fraction.glsl"
#include "lib/mirror_virtual_light.glsl"
#include "lib/polygon_orientation.glsl"
#include "lib/constants.glsl"
mat3 srefl_polygon_cone_trace(vec3 F, vec3 S, float rho, vec3 P, vec3 n) {
    float vn = abs(dot(S - F, n));
    return srefl_cone_trace_ellipse(F - P, S - P, vn - rho > 1e-6 * vn ? rho : 0.0, vec3(0.0), n);
}
bool srefl_polygon_mirror_lit(vec3 F, vec3 N, vec3 L, float rho, vec3 P, vec3 n, out vec3 v, out float a,
                              out float b, out mat3 e) {
    a = dot(L - P, n);
    b = dot(F - P, n);
    vec3 Lv = srefl_mirror_virtual_light(L, P, n);
    v = Lv - F;
    e = mat3(0.0);
    if (a * b <= 0.0 || L.y <= 0.0 || dot(N, v) <= 0.0) return false;
    vec3 q = (F - P) + (b / (a + b)) * v;  // Q0 - P, in the plane
    if (q.y + P.y < 0.0) return false;
    e = srefl_polygon_cone_trace(F, Lv, rho, P, n);
    return true;
}
bool srefl_polygon_edge_cover(mat3 e, vec3 qx, vec3 qy, vec3 P, vec3 n, vec4 V[16], int count, out float lost,
                              out int straddling, out float lone_t, out float lone_h, out vec3 lone_u) {
    vec3 X = e[0], major = e[1], minor = e[2];
    float orientation = srefl_polygon_orientation(P, n, V, count);
    lost = 0.0;
    straddling = 0;
    lone_t = 0.0;
    lone_h = 0.0;
    lone_u = vec3(0.0);
    for (int i = 0; i < 16; ++i) {
        if (i >= count) break;
        int j = i + 1 == count ? 0 : i + 1;
        vec3 m = orientation * cross(n, V[j].xyz - V[i].xyz);  // inward, |edge| long
        vec3 u = m * inversesqrt(dot(m, m));
        float t = dot(u, X - (V[i].xyz - P));
        float um = dot(u, major), uv = dot(u, minor), ux = dot(u, qx), uy = dot(u, qy);
        float h = sqrt(um * um + uv * uv + (ux * ux + uy * uy) / 3.0);
        if (t <= -h) return false;
        if (abs(t) < h) {
            ++straddling;
            lone_t = t;
            lone_h = h;
            lone_u = u;
        }
        lost += 1.0 - srefl_halfplane_disc_fraction(t, h);
    }
    return true;
}
float srefl_polygon_trace_share(mat3 e, vec3 g, float lost, int straddling, float lone_t, float lone_h, vec3 lone_u,
                                vec3 P, vec4 V[16], int count) {
    if (straddling == 0) return 1.0;
    vec3 X = e[0], major = e[1], minor = e[2];
    vec2 gz = vec2(dot(g, major), dot(g, minor));
    if (straddling == 1) {
        float x = lone_t / lone_h;
        float w2 = max(0.0, (1.0 - x) * (1.0 + x));
        vec2 uz = vec2(dot(lone_u, major), dot(lone_u, minor)) / lone_h;
        return 1.0 - lost + dot(gz, uz) * SREFL_TWO_THIRDS_INV_PI * w2 * sqrt(w2);
    }
    float major2 = dot(major, major), minor2 = dot(minor, minor);
    vec2 W[16];
    for (int i = 0; i < 16; ++i) {
        if (i >= count) break;
        vec3 x = (V[i].xyz - P) - X;
        W[i] = vec2(dot(x, major) / major2, dot(x, minor) / minor2);
    }
    vec3 o = srefl_disc_polygon_overlap(W, count);
    return o.x + dot(gz, o.yz);
}
#endif
