// srefl_disc_polygon_overlap: the unit disc about the origin against a convex polygon
// (docs/physics.md, "Lights with a size", "Polygon"): the exact corner term of the polygon closed
// forms, whose trace meets two edges or more.
//   W      the polygon's vertices in order (either winding) in W[0..count), in units of the disc's
//          radius, the disc's center at the origin
//   count  3 to 16
// Returns (f, m): f the fraction of the disc's area inside the polygon, m the first moment of the
// inside part over pi (under a weight 1 + g.x the inside holds the share f + g.m of the disc's).
// The area is the signed sum over the edges of the disc's overlap with the triangle (origin, W_i,
// W_i+1), + where the origin is inside the edge's line: the edge clipped to the disc gives a
// triangle d (x1 - x0)/2 (d the origin's distance inside the line, x0..x1 the clipped part along
// it), the parts outside give sectors spanning under pi. A sector's half-angle atan2(s, c) comes
// from its unit end vectors a, b, s = |b - a|/2, c = |a + b|/2 >= 0, as srefl_circular_segment(s, c)
// + s c: no trigonometry, and float-stable (the segment keeps its digits as it shrinks). Its moment
// is (1/3)(b_y - a_y, a_x - b_x) counter-clockwise, a triangle's its area times its centroid.
// d is taken from the edge's nearer end: a corner near the disc keeps its digits however far
// the polygon's other vertices lie. Fast paths, exact and trig-free: an edge with d <= -1 gives 0, none with |d| < 1 gives (1, 0),
// one gives the half-plane's share (srefl_halfplane_disc_fraction(d, 1), moment
// (2/3)(1 - d^2)^(3/2)/pi along the inward normal). Float32 error (DiscPolygonOverlap_GL.Float32,
// llvmpipe): 2.2e-7 absolute in f, 5.9e-8 in m. Twin: srefl::ref::disc_polygon_overlap
// (host/reference/disc_polygon_overlap.hpp).
// Error: float32 <= 2.3e-7 abs (f and each component of m; 3e4 random polygons of 3 to 8 vertices
//   0.5 to 1e3 radii across, the disc near a corner); model 0 (exact);
//   measured by HeaderErrors_GL.disc_polygon_overlap
#ifndef SREFL_DISC_POLYGON_OVERLAP
#define SREFL_DISC_POLYGON_OVERLAP
#include "lib/circular_segment.glsl"
#include "lib/halfplane_disc_fraction.glsl"
#include "lib/constants.glsl"
vec3 srefl_disc_polygon_overlap(vec2 W[16], int count) {
    float twice_area = 0.0;
    for (int i = 0; i < 16; ++i) {
        if (i >= count) break;
        vec2 a = W[i], b = W[i + 1 == count ? 0 : i + 1];
        twice_area += a.x * b.y - a.y * b.x;
    }
    float sigma = twice_area > 0.0 ? 1.0 : -1.0;  // +1: counter-clockwise, inside on the left
    // One pass over the edges: the fast paths' classification and the signed sum together.
    int straddling = 0;
    float lone_d = 0.0;
    vec2 lone_inward = vec2(0.0);
    float area = 0.0;
    vec2 moment = vec2(0.0);
    for (int i = 0; i < 16; ++i) {
        if (i >= count) break;
        vec2 a = W[i], b = W[i + 1 == count ? 0 : i + 1];
        float len = length(b - a);
        if (!(len > 0.0)) continue;  // a repeated vertex: no edge
        vec2 tau = (b - a) / len;
        vec2 inward = sigma * vec2(-tau.y, tau.x);
        float d = -dot(inward, dot(a, a) < dot(b, b) ? a : b);  // rounded as the nearer end
        if (d <= -1.0) return vec3(0.0);
        if (d < 1.0) {
            ++straddling;
            lone_d = d;
            lone_inward = inward;
        }
        float sign_d = sign(d);
        float xa = dot(tau, a), xb = dot(tau, b);
        float w = abs(d) < 1.0 ? sqrt((1.0 - d) * (1.0 + d)) : 0.0;
        // Up to two sectors (from a to the chord, from the chord to b), or one for the whole edge.
        vec2 s0a = vec2(0.0), s0b = vec2(0.0), s1a = vec2(0.0), s1b = vec2(0.0);
        bool sector0 = false, sector1 = false;
        if (!(abs(d) < 1.0) || xb <= -w || xa >= w) {
            s0a = normalize(a);
            s0b = normalize(b);
            sector0 = true;
        } else {
            float x0 = max(xa, -w), x1 = min(xb, w);
            vec2 p0 = -d * inward + x0 * tau, p1 = -d * inward + x1 * tau;
            float triangle = 0.5 * d * (x1 - x0);
            area += triangle;
            moment += triangle / 3.0 * (p0 + p1);
            if (xa < -w) {
                s0a = normalize(a);
                s0b = p0;
                sector0 = true;
            }
            if (xb > w) {
                s1a = p1;
                s1b = normalize(b);
                sector1 = true;
            }
        }
        for (int j = 0; j < 2; ++j) {
            if (!(j == 0 ? sector0 : sector1)) continue;
            vec2 sa = j == 0 ? s0a : s1a, sb = j == 0 ? s0b : s1b;
            float s = 0.5 * length(sb - sa), c = 0.5 * length(sa + sb);
            area += sign_d * (srefl_circular_segment(s, c) + s * c);
            moment += sigma / 3.0 * vec2(sb.y - sa.y, sa.x - sb.x);
        }
    }
    if (straddling == 0) return vec3(1.0, 0.0, 0.0);
    if (straddling == 1) {
        float w2 = max(0.0, (1.0 - lone_d) * (1.0 + lone_d));
        return vec3(srefl_halfplane_disc_fraction(lone_d, 1.0), lone_inward * (SREFL_TWO_THIRDS_INV_PI * w2 * sqrt(w2)));
    }
    return vec3(clamp(area / SREFL_PI, 0.0, 1.0), moment / SREFL_PI);
}
#endif
