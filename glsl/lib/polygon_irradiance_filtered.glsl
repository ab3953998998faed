// srefl_polygon_irradiance_filtered: a pixel's E at a floor point from a flat convex mirror
// polygon, its edges filtered over the pixel's footprint (docs/physics.md, "Filtered edges").
//   F       the pixel's center on the receiver, N the receiver's unit normal (the floor: (0, 1, 0))
//   Fx, Fy  the pixel's footprint on the floor (srefl_mirror_footprint_width)
//   L       the light's center, I its intensity [W/sr], rho its radius (0: a point)
//   P       a point of the polygon's plane (its centroid), n the plane's unit normal (either side)
//   V       the vertices in order (either winding) in V[0..count).xyz, .w unused; count 3 to 16
//   R       the reflectance in [0, 1]
// Returns [W/m^2] srefl_polygon_irradiance_sized with the blur whose support towards each edge's
// inward normal u is h = sqrt(h_light^2 + h_pixel^2): the light's trace (srefl_cone_trace_ellipse;
// 0 for a point) and the pixel's footprint carried onto the plane (srefl_mirror_footprint_width
// along u) in quadrature. Both squared supports are quadratic forms in u, so the blur is one
// ellipse (form S, their sum) about the trace's center: one edge across it gives its half-plane's
// share of the disc of radius h, as before; two or more (a corner within the blur) take S = A A^T's
// ellipse to the unit disc by A^-1 (Cholesky) and clip it by the outline exactly
// (srefl_disc_polygon_overlap), where the per-edge losses summed had counted the corner's overlap
// twice. The light's linear weight pulls on the moment through the blur by A^-1 S_light g (the
// light's share of an offset, as for Gaussians): Fx = Fy = 0 is the sized form.
// Twin: srefl::ref::polygon_irradiance_filtered
// (host/reference/filtered_edge.hpp).
// Error: float32 <= 4.3e-7 rel-L1 (64^2 floor maps over the lit patch and a tenth around, the
//   polygons of polygon_irradiance_exact, rho/|L - P| 0 to 0.3, the map's own pixel); model <=
//   2.8e-3 rel-L1 (against the pixel's mean of the exact point formula (32^2 sub-samples), 32^2
//   maps, point lights, the same polygons); measured by HeaderErrors_GL.polygon_irradiance_filtered
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_POLYGON_IRRADIANCE_FILTERED
#define SREFL_POLYGON_IRRADIANCE_FILTERED
#include "lib/polygon_edge_cover.glsl"
#include "lib/constants.glsl"
float srefl_polygon_irradiance_filtered(vec3 F, vec3 N, vec3 Fx, vec3 Fy, vec3 L, float I, float rho, vec3 P, vec3 n,
                                        vec4 V[16], int count, float R) {
    vec3 v;
    float a, b;
    mat3 e;  // the light's trace as srefl_polygon_irradiance_sized takes it (relative to P)
    if (!srefl_polygon_mirror_lit(F, N, L, rho, P, n, v, a, b, e)) return 0.0;
    // The pixel's footprint carried onto the plane (srefl_mirror_footprint_width's dQ: its width
    // towards u is |(u.dQx, u.dQy)|/sqrt(3)).
    float s = b / (a + b);
    float g_q = a / ((a + b) * (a + b));
    vec3 dQx = (1.0 - s) * Fx + g_q * dot(Fx, n) * v, dQy = (1.0 - s) * Fy + g_q * dot(Fy, n) * v;
    float lost, lone_t, lone_h;
    int straddling;
    vec3 lone_u;
    if (!srefl_polygon_edge_cover(e, dQx, dQy, P, n, V, count, lost, straddling, lone_t, lone_h, lone_u)) return 0.0;
    vec3 X = e[0], major = e[1], minor = e[2];
    float fraction = 1.0;
    if (straddling > 0) {
        // The blur as the ellipse whose squared support towards every u is h^2 above: the form
        // S = major major^T + minor minor^T + (dQx dQx^T + dQy dQy^T)/3 on the plane; S = A A^T
        // (Cholesky in e1, e2), A^-1 takes it to the unit disc.
        vec3 e1 = normalize(cross(n, abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
        vec3 e2 = cross(n, e1);
        float M1 = dot(major, e1), M2 = dot(major, e2), m1 = dot(minor, e1), m2 = dot(minor, e2);
        float x1 = dot(dQx, e1), x2 = dot(dQx, e2), y1 = dot(dQy, e1), y2 = dot(dQy, e2);
        float S11 = M1 * M1 + m1 * m1 + (x1 * x1 + y1 * y1) / 3.0;
        float S12 = M1 * M2 + m1 * m2 + (x1 * x2 + y1 * y2) / 3.0;
        float S22 = M2 * M2 + m2 * m2 + (x2 * x2 + y2 * y2) / 3.0;
        float flat_floor = 1e-12 * (S11 + S22);  // a blur flat to a segment: keep A invertible
        float l11 = sqrt(max(S11, flat_floor)), l21 = S12 / l11;
        float l22 = sqrt(max(S22 - l21 * l21, flat_floor));
        // The light's weight, linear over its trace (gradient g, as the sized form), seen through
        // the blur: the light's part of an offset is S_light S^-1 of the whole, so in the disc's
        // frame the pull is A^-1 S_light g.
        vec3 D = X - (F - P);
        vec3 g = N / dot(N, D) - (4.0 / dot(D, D)) * D;
        vec3 Sg = dot(g, major) * major + dot(g, minor) * minor;
        float gz1 = dot(Sg, e1) / l11;
        vec2 gz = vec2(gz1, (dot(Sg, e2) - l21 * gz1) / l22);
        if (straddling == 1) {
            // One edge: its half-plane; the moment along its normal in the disc's frame, A^T u/h.
            float u1 = dot(lone_u, e1), u2 = dot(lone_u, e2);
            vec2 uz = vec2(l11 * u1 + l21 * u2, l22 * u2) / lone_h;
            float x = lone_t / lone_h;
            float w2 = max(0.0, (1.0 - x) * (1.0 + x));
            fraction = 1.0 - lost + dot(gz, uz) * SREFL_TWO_THIRDS_INV_PI * w2 * sqrt(w2);
        } else {
            vec2 W[16];
            for (int i = 0; i < 16; ++i) {
                if (i >= count) break;
                vec3 x = (V[i].xyz - P) - X;
                float c1 = dot(x, e1) / l11;
                W[i] = vec2(c1, (dot(x, e2) - l21 * c1) / l22);
            }
            vec3 o = srefl_disc_polygon_overlap(W, count);
            fraction = o.x + dot(gz, o.yz);
        }
        fraction = fraction < 1e-6 ? 0.0 : min(fraction, 1.0);  // as srefl_polygon_irradiance_sized
    }
    float d2 = dot(v, v);
    return fraction > 0.0 ? R * I * dot(N, v) / (d2 * sqrt(d2)) * fraction : 0.0;
}
#endif
