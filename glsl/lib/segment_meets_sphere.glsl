// srefl_segment_meets_sphere: whether the segment a-b enters the sphere (docs/physics.md
// "Occlusion"): its closest approach to C, within the segment, is under r.
//   a, b  the segment's ends
//   C, r  the sphere's center and radius
// Touching (distance r) does not block. Twin: ref::segment_meets_sphere (reference/occlusion.hpp).
// Error: float32 <= 3.8e-7 band (of the segment's length; 4e4 segments with both ends within 2 of
//   a sphere of radius 0.6); model 0 (exact); measured by HeaderErrors_GL.segment_meets_sphere
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_SEGMENT_MEETS_SPHERE
#define SREFL_SEGMENT_MEETS_SPHERE
bool srefl_segment_meets_sphere(vec3 a, vec3 b, vec3 C, float r) {
    vec3 d = b - a, ac = C - a;
    float dd = dot(d, d);
    // The closest point's parameter, clamped to the segment; a zero-length segment is its point.
    float t = dd > 0.0 ? clamp(dot(ac, d) / dd, 0.0, 1.0) : 0.0;
    vec3 q = ac - t * d;
    return dot(q, q) < r * r;
}
#endif
