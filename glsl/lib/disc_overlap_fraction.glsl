// srefl_disc_overlap_fraction: the fraction of circle 1 (radius r1, center at distance d from
// circle 2's) that lies inside circle 2 (radius r2): the two-circle lens area over pi r1^2
// (docs/physics.md, "Lights with a size"). Lengths in any one unit.
// Fast paths without trigonometry: wholly inside 1, wholly outside 0, circle 2 inside circle 1
// r2^2/r1^2. A partial overlap is two circular segments (srefl_circular_segment) whose sines are
// the half-chord y over each radius, y = 2 K/d from the triangle (d, r1, r2)'s area K by the
// stable Heron form (sides sorted), and whose signed cosines are x_i/r_i, x_i = (d^2 + r_i^2 -
// r_j^2)/(2 d) with the two largest lengths subtracted first: no cosine near 1 is formed, so a
// small trace on a large disc, and two nearly coincident circles, keep their digits.
// Float32 error: <= 1e-6 absolute in the fraction (4.5e-7 measured on llvmpipe) over 2e5 random overlaps with r1/r2 from 1e-3 to
// 1e3 (tests/gl/test_probe_kinds.cpp, ProbeKinds_GL.OverlapFractionsFloat32); the former
// acos(c) - c sqrt(1 - c^2) form was off by 1e-2 relative for a 0.07 trace fraction.
// Twin: srefl::ref::disc_overlap_fraction.
// Error: float32 <= 6.0e-7 abs (5e4 random pairs of circles, r1/r2 1e-3 to 1e3, d 0 to 1.2 (r1 +
//   r2)); model 0 (exact); measured by HeaderErrors_GL.disc_overlap_fraction
#ifndef SREFL_DISC_OVERLAP_FRACTION
#define SREFL_DISC_OVERLAP_FRACTION
#include "lib/circular_segment.glsl"
#include "lib/disc_overlap_chord_offset.glsl"
#include "lib/constants.glsl"
float srefl_disc_overlap_fraction(float d, float r1, float r2) {
    if (d + r1 <= r2) return 1.0;
    if (d >= r1 + r2) return 0.0;
    if (d + r2 <= r1) return r2 * r2 / (r1 * r1);
    float a = max(d, max(r1, r2)), c = min(d, min(r1, r2));
    float b = max(min(d, r1), min(max(d, r1), r2));  // the median
    float K4 = sqrt(max(0.0, (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c))));  // 4 K
    float y = 0.5 * K4 / d;
    float x1 = srefl_disc_overlap_chord_offset(d, r1, r2), x2 = srefl_disc_overlap_chord_offset(d, r2, r1);
    float area = r1 * r1 * srefl_circular_segment(min(y / r1, 1.0), clamp(x1 / r1, -1.0, 1.0))
               + r2 * r2 * srefl_circular_segment(min(y / r2, 1.0), clamp(x2 / r2, -1.0, 1.0));
    return clamp(area / (SREFL_PI * r1 * r1), 0.0, 1.0);
}
#endif
