// srefl_segment_meets_cylinder: whether the segment a-b meets the cylinder's side surface within
// its height (docs/physics.md "Occlusion"): a root t in [0, 1] of |(a + t (b - a) - C)_perp| = r
// whose axial coordinate is within h/2. The caps are open.
//   a, b     the segment's ends
//   C, axis  the center and unit axis
//   r, h     the radius and height
// Twin: ref::segment_meets_cylinder (reference/occlusion.hpp).
// Error: float32 <= 3.8e-7 band (of the segment's length; 4e4 segments with both ends within 2 of
//   a cylinder of radius 0.5, height 2, oblique axis); model 0 (exact);
//   measured by HeaderErrors_GL.segment_meets_cylinder
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_SEGMENT_MEETS_CYLINDER
#define SREFL_SEGMENT_MEETS_CYLINDER
bool srefl_segment_meets_cylinder(vec3 a, vec3 b, vec3 C, vec3 axis, float r, float h) {
    vec3 d = b - a, ac = a - C;
    vec3 op = ac - dot(ac, axis) * axis, dp = d - dot(d, axis) * axis;
    float A = dot(dp, dp), B = dot(op, dp), c = dot(op, op) - r * r;
    if (!(A > 0.0)) return false;  // parallel to the axis: never through the side surface
    // The discriminant as A (r^2 - |hp|^2), hp the line's closest approach to the axis (no
    // B^2 - A c cancellation); the roots as c / q and q / A (no cancellation in either).
    vec3 hp = op - (B / A) * dp;
    float disc = A * (r * r - dot(hp, hp));
    if (disc < 0.0) return false;
    float q = -B - (B < 0.0 ? -1.0 : 1.0) * sqrt(disc);
    float t0 = q != 0.0 ? c / q : 0.0, t1 = q / A;
    if (t0 >= 0.0 && t0 <= 1.0 && abs(dot(ac + t0 * d, axis)) <= 0.5 * h) return true;
    return t1 >= 0.0 && t1 <= 1.0 && abs(dot(ac + t1 * d, axis)) <= 0.5 * h;
}
#endif
