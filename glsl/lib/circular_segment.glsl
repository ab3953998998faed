// srefl_circular_segment: theta - sin(theta) cos(theta) for the half-angle theta in [0, pi] a
// chord subtends at a circle's center, from s = sin(theta) >= 0 and c = cos(theta) (signed):
// a circular segment's area over r^2 (docs/physics.md, "Lights with a size").
// Why not acos(c) - c s: for a small theta the two terms agree to ~theta^2 of their size, and
// GLSL leaves acos' and atan's precision open (Mesa llvmpipe's are polynomials, 3.4e-6 absolute
// for atan): they cost a 0.07 overlap fraction 1 % and a penumbra's E 5e-5. So no trigonometry:
// for s <= 0.3 with c > 0 the series asin(s) - s sqrt(1 - s^2) =
// s^3 (2/3 + s^2/5 + 3 s^4/28 + 5 s^6/72 + 35 s^8/704) (truncation <= 4e-7 relative); otherwise
// theta = 2 atan(tan(theta/2)), tan(theta/2) = s/(1 + c) (c >= 0) or pi/2 - atan(s/(1 - c))
// (c < 0), each atan of x in [0, 1] by three half-angle steps x/(1 + sqrt(1 + x^2)) (to <= 0.0985)
// and its series to x^9 (truncation 1e-12): sqrt and division only, float rounding only; there
// theta - s c >= 0.018 and the terms no longer cancel badly.
// Twin: srefl::ref::circular_segment (host/reference/sized_light.hpp).
// Error: float32 <= 7.0e-7 abs (2e4 theta over [0, pi], dense at both ends); model 0 (exact: the
//   series' truncation, 4e-7 relative, is below float32's);
//   measured by HeaderErrors_GL.circular_segment
#ifndef SREFL_CIRCULAR_SEGMENT
#define SREFL_CIRCULAR_SEGMENT
#include "lib/constants.glsl"
float srefl_circular_segment(float s, float c) {
    if (c > 0.0 && s <= 0.3) {
        float s2 = s * s;
        return s2 * s * (2.0 / 3.0 + s2 * (0.2 + s2 * (3.0 / 28.0 + s2 * (5.0 / 72.0 + s2 * (35.0 / 704.0)))));
    }
    float x = c >= 0.0 ? s / (1.0 + c) : s / (1.0 - c);  // in [0, 1]
    for (int i = 0; i < 3; ++i) x = x / (1.0 + sqrt(1.0 + x * x));
    float x2 = x * x;
    float atan_x = 8.0 * x * (1.0 - x2 * (1.0 / 3.0 - x2 * (0.2 - x2 * (1.0 / 7.0 - x2 * (1.0 / 9.0)))));
    float theta = 2.0 * (c >= 0.0 ? atan_x : SREFL_HALF_PI - atan_x);
    return theta - s * c;
}
#endif
