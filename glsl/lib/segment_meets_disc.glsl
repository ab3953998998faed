// srefl_segment_meets_disc: whether the segment a-b crosses the disc (docs/physics.md
// "Occlusion"): a and b strictly on opposite sides of its plane, the crossing strictly inside
// the rim.
//   a, b  the segment's ends
//   P, n  the disc's center and unit normal
//   r     its radius
// Twin: ref::segment_meets_disc (reference/occlusion.hpp).
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_SEGMENT_MEETS_DISC
#define SREFL_SEGMENT_MEETS_DISC
bool srefl_segment_meets_disc(vec3 a, vec3 b, vec3 P, vec3 n, float r) {
    float sa = dot(a - P, n), sb = dot(b - P, n);
    if (!((sa > 0.0 && sb < 0.0) || (sa < 0.0 && sb > 0.0))) return false;
    // sa / (sa - sb): opposite signs, no cancellation.
    vec3 rel = a + (sa / (sa - sb)) * (b - a) - P;
    return dot(rel, rel) < r * r;
}
#endif
