// srefl_segment_meets_disc: whether the segment a-b crosses the disc (docs/physics.md
// "Occlusion"): a and b strictly on opposite sides of its plane, the crossing strictly inside
// the rim.
//   a, b  the segment's ends
//   P, n  the disc's center and unit normal
//   r     its radius
// Twin: ref::segment_meets_disc (reference/occlusion.hpp).
// Error: float32 <= 1.3e-7 band (of the segment's length; 4e4 segments with both ends within 2 of
//   a tilted disc of radius 0.8); model 0 (exact); measured by HeaderErrors_GL.segment_meets_disc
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
