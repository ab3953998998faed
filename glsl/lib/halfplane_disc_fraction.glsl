// srefl_halfplane_disc_fraction: the fraction of a disc of radius h whose center is at signed
// distance t from a line (t > 0: inside the half-plane) that lies in the half-plane
// (docs/physics.md, "Lights with a size"): 1/2 + (x sqrt(1 - x^2) + asin x)/pi, x = t/h.
// 1 or 0 without trigonometry when |t| >= h; h = 0 is a step. Exact (float rounding only);
// twin: srefl::ref::halfplane_disc_fraction.
#ifndef SREFL_HALFPLANE_DISC_FRACTION
#define SREFL_HALFPLANE_DISC_FRACTION
float srefl_halfplane_disc_fraction(float t, float h) {
    if (t >= h) return 1.0;
    if (t <= -h) return 0.0;
    float x = t / h;
    return 0.5 + (x * sqrt(1.0 - x * x) + asin(x)) / 3.14159265;
}
#endif
