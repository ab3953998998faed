// srefl_halfplane_disc_fraction: the fraction of a disc of radius h whose center is at signed
// distance t from a line (t > 0: inside the half-plane) that lies in the half-plane
// (docs/physics.md, "Lights with a size"): 1/2 + (x sqrt(1 - x^2) + asin x)/pi, x = t/h, computed
// as the circular segment beyond the line (srefl_circular_segment with sine sqrt((1 - |x|)(1 + |x|))
// and cosine |x|) over pi, taken from 1 where x > 0: the segment keeps its digits as it shrinks
// (float32 asin near |x| = 1 does not). 1 or 0 without trigonometry when |t| >= h; h = 0 is a step.
// Float32 error: <= 2e-7 absolute (ProbeKinds_GL.OverlapFractionsFloat32). Twin:
// srefl::ref::halfplane_disc_fraction.
// Error: float32 <= 2.4e-7 abs (t/h over [-1.1, 1.1], h 1e-3 to 1e3); model 0 (exact);
//   measured by HeaderErrors_GL.halfplane_disc_fraction
#ifndef SREFL_HALFPLANE_DISC_FRACTION
#define SREFL_HALFPLANE_DISC_FRACTION
#include "lib/circular_segment.glsl"
#include "lib/constants.glsl"
float srefl_halfplane_disc_fraction(float t, float h) {
    if (t >= h) return 1.0;
    if (t <= -h) return 0.0;
    float x = abs(t / h);
    float beyond = srefl_circular_segment(sqrt((1.0 - x) * (1.0 + x)), x) / SREFL_PI;
    return t > 0.0 ? 1.0 - beyond : beyond;
}
#endif
