// srefl_segment_meets_polygon: whether the segment a-b crosses the convex polygon
// (docs/physics.md "Occlusion"): opposite sides of its plane strictly, the crossing inside the
// outline (on an edge counts as inside).
//   a, b      the segment's ends
//   P, n      a point of the plane (the centroid) and the unit normal the vertices turn
//             counter-clockwise about
//   V, count  the vertices (xyz), count of them, 3 to 16
// Twin: ref::segment_meets_polygon (reference/occlusion.hpp).
#ifndef SREFL_SEGMENT_MEETS_POLYGON
#define SREFL_SEGMENT_MEETS_POLYGON
bool srefl_segment_meets_polygon(vec3 a, vec3 b, vec3 P, vec3 n, vec4 V[16], int count) {
    float sa = dot(a - P, n), sb = dot(b - P, n);
    if (!((sa > 0.0 && sb < 0.0) || (sa < 0.0 && sb > 0.0))) return false;
    vec3 q = a + (sa / (sa - sb)) * (b - a);
    for (int i = 0; i < 16; ++i) {
        if (i >= count) break;
        vec3 v0 = V[i].xyz, v1 = V[i + 1 < count ? i + 1 : 0].xyz;
        if (dot(cross(v1 - v0, q - v0), n) < 0.0) return false;
    }
    return true;
}
#endif
