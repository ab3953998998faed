// srefl_disc_rim_fraction: the weighted share of a circle that lies in a disc, the disc given by
// its rim's distance (docs/physics.md, "Lights with a size").
//   t      the signed distance from the circle's center to the disc's rim (> 0: inside the disc)
//   h      the circle's radius (> 0), rc the disc's radius; the disc's center along +x
//   slope  the weight's slope along x, curv its radial term: weight 1 + slope x - curv |xi|^2
// Returns the integral of the weight over the lens over the same over the circle, in [0, 1].
// The lens is two circular segments (srefl_circular_segment) on the common chord, whose offset from
// the circle's center is (h^2 - t (2 rc - t))/(2 d), d = rc - t: no d - rc is formed, so a small
// circle on a huge disc keeps its digits. Its first moment is d A2 (A2 the disc's segment: the two
// segments' (2/3) y^3 about their own centers cancel), its polar moment h^2 A1/2 + y^3 x1/3 +
// (rc^2/2 + d^2) A2 + y^3 x2/3 - 4 d y^3/3 (y the half-chord, x1 and x2 = d - x1 the chord's offsets;
// a difference of terms ~ rc y^3, so past rc = 30 h the disc's thin sliver as A2 (x1^2 + y^2/5)).
// Fast paths, exact: t >= h gives 1, t <= -h gives 0. slope = curv = 0: the lens's area fraction.
// Float32: <= 9.1e-7 absolute against the twin over 3e4 lenses, h/rc from 1e-4 to 3 (llvmpipe,
// tests/gl/test_disc_rim.cpp); with the weight's slope and curvature, the Error line.
// Twin: srefl::ref::disc_rim_fraction (host/reference/sized_light.hpp).
// Error: float32 <= 2.3e-6 abs (3e4 random lenses, h/rc 1e-4 to 3, |slope| h <= 0.5, curv h^2 <=
//   0.5); model 0 (exact); measured by HeaderErrors_GL.disc_rim_fraction
#ifndef SREFL_DISC_RIM_FRACTION
#define SREFL_DISC_RIM_FRACTION
#include "lib/circular_segment.glsl"
#include "lib/constants.glsl"
float srefl_disc_rim_fraction(float t, float h, float rc, float slope, float curv) {
    if (t >= h) return 1.0;
    if (t <= -h) return 0.0;
    float d = rc - t;
    float area, moment, polar;
    if (2.0 * rc - t <= h) {  // the disc wholly inside the circle
        area = SREFL_PI * rc * rc;
        moment = d * area;
        polar = area * (0.5 * rc * rc + d * d);
    } else {
        float x1 = clamp((h * h - t * (2.0 * rc - t)) / (2.0 * d), -h, h);
        float x2 = d - x1;
        float y = sqrt(max(0.0, (h - x1) * (h + x1)));
        float A1 = h * h * srefl_circular_segment(min(y / h, 1.0), x1 / h);
        float A2 = rc * rc * srefl_circular_segment(min(y / rc, 1.0), clamp(x2 / rc, -1.0, 1.0));
        float y3 = y * y * y;
        area = A1 + A2;
        moment = d * A2;
        float polar2 = rc <= 30.0 * h ? (0.5 * rc * rc + d * d) * A2 + y3 * x2 / 3.0 - 4.0 * d * y3 / 3.0
                                      : A2 * (x1 * x1 + 0.2 * y * y);
        polar = 0.5 * h * h * A1 + y3 * x1 / 3.0 + polar2;
    }
    float whole = SREFL_PI * h * h * (1.0 - 0.5 * curv * h * h);
    return clamp((area + slope * moment - curv * polar) / whole, 0.0, 1.0);
}
#endif
