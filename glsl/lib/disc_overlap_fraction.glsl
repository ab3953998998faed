// srefl_disc_overlap_fraction: the fraction of circle 1 (radius r1, center at distance d from
// circle 2's) that lies inside circle 2 (radius r2): the two-circle lens area over pi r1^2
// (docs/physics.md, "Lights with a size"). Lengths in any one unit.
// Fast paths without trigonometry: wholly inside 1, wholly outside 0, circle 2 inside circle 1
// r2^2/r1^2; only a partial overlap pays two acos. Exact (float rounding only); twin:
// srefl::ref::disc_overlap_fraction.
#ifndef SREFL_DISC_OVERLAP_FRACTION
#define SREFL_DISC_OVERLAP_FRACTION
float srefl_disc_overlap_fraction(float d, float r1, float r2) {
    if (d + r1 <= r2) return 1.0;
    if (d >= r1 + r2) return 0.0;
    if (d + r2 <= r1) return r2 * r2 / (r1 * r1);
    float c1 = clamp((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1), -1.0, 1.0);
    float c2 = clamp((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2), -1.0, 1.0);
    float area = r1 * r1 * (acos(c1) - c1 * sqrt(1.0 - c1 * c1))
               + r2 * r2 * (acos(c2) - c2 * sqrt(1.0 - c2 * c2));
    return clamp(area / (3.14159265 * r1 * r1), 0.0, 1.0);
}
#endif
