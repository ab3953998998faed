// srefl_segment_meets_cone: whether the segment a-b meets the cone's (frustum's) side surface
// within its height (docs/physics.md "Occlusion", "Cones"): a root t in [0, 1] of
// |(q)_perp| = r0 + k (q.axis + h/2), q = a + t (b - a) - C, k = (r1 - r0)/h, whose axial
// coordinate is within h/2 and whose radius is >= 0 (the squared form's other nappe is not the
// frustum). The ends are open.
//   a, b     the segment's ends
//   C, axis  the center and unit axis
//   r0, r1   the radii at C - axis h/2 and C + axis h/2 (>= 0, not both 0); h the height
// Twin: ref::segment_meets_cone (reference/cone.hpp).
// Error: float32 <= 1.3e-6 band (of the segment's length; 4e4 segments with both ends within 2 of
//   a frustum of radii 0.2 and 0.7, height 2, oblique axis); model 0 (exact);
//   measured by HeaderErrors_GL.segment_meets_cone
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_SEGMENT_MEETS_CONE
#define SREFL_SEGMENT_MEETS_CONE
bool srefl_segment_meets_cone(vec3 a, vec3 b, vec3 C, vec3 axis, float r0, float r1, float h) {
    vec3 d = b - a, ac = a - C;
    float z0 = dot(ac, axis), dz = dot(d, axis);
    vec3 op = ac - z0 * axis, dp = d - dz * axis;
    float k = (r1 - r0) / h;
    // |op + t dp|^2 = (rho0 + t rho1)^2: A t^2 + 2 B t + c = 0, c taken as (|op| - rho0)(|op| + rho0).
    float rho0 = r0 + k * (z0 + 0.5 * h), rho1 = k * dz;
    float A = dot(dp, dp) - rho1 * rho1, B = dot(op, dp) - rho0 * rho1;
    float lp = length(op);
    float c = (lp - rho0) * (lp + rho0);
    float disc = B * B - A * c;
    if (disc < 0.0) return false;
    // The roots as c / q and q / A (no cancellation in either; A -> 0, the segment along a
    // generator, leaves c / q and an infinite root, which fails the range test).
    float q = -B - (B < 0.0 ? -1.0 : 1.0) * sqrt(disc);
    if (q == 0.0) return false;
    float t0 = c / q, t1 = q / A;
    if (t0 >= 0.0 && t0 <= 1.0 && abs(z0 + t0 * dz) <= 0.5 * h && rho0 + t0 * rho1 >= 0.0) return true;
    return t1 >= 0.0 && t1 <= 1.0 && abs(z0 + t1 * dz) <= 0.5 * h && rho0 + t1 * rho1 >= 0.0;
}
#endif
