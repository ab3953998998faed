// srefl_segment_meets_polygon: whether the segment a-b crosses the convex polygon
// (docs/physics.md "Occlusion"): opposite sides of its plane strictly, the crossing inside the
// outline (on an edge counts as inside).
//   a, b      the segment's ends
//   P, n      a point of the plane (the centroid) and its unit normal (either side)
//   V, count  the vertices (xyz) in order (either winding), count of them, 3 to 16
// Twin: ref::segment_meets_polygon (reference/occlusion.hpp).
// Error: float32 <= 1.3e-7 band (of the segment's length; 4e4 segments with both ends within 2 of
//   a tilted hexagon 2 across); model 0 (exact); measured by HeaderErrors_GL.segment_meets_polygon
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_SEGMENT_MEETS_POLYGON
#define SREFL_SEGMENT_MEETS_POLYGON
#include "lib/polygon_orientation.glsl"
bool srefl_segment_meets_polygon(vec3 a, vec3 b, vec3 P, vec3 n, vec4 V[16], int count) {
    float sa = dot(a - P, n), sb = dot(b - P, n);
    if (!((sa > 0.0 && sb < 0.0) || (sa < 0.0 && sb > 0.0))) return false;
    vec3 q = a + (sa / (sa - sb)) * (b - a);
    // The side tests about m, the normal the vertices turn counter-clockwise about: n itself,
    // exactly, when they already do (so the host's polygons keep their bits), else -n.
    vec3 m = srefl_polygon_orientation(P, n, V, count) * n;
    for (int i = 0; i < 16; ++i) {
        if (i >= count) break;
        vec3 v0 = V[i].xyz, v1 = V[i + 1 < count ? i + 1 : 0].xyz;
        if (dot(cross(v1 - v0, q - v0), m) < 0.0) return false;
    }
    return true;
}
#endif
