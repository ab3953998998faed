// srefl_disc_overlap_chord_offset: for two circles of radii ri and rj whose centers are d apart
// (d > 0) and whose rims cross, the signed distance from circle i's center to their common
// chord, towards circle j: (d^2 + ri^2 - rj^2)/(2 d) (docs/physics.md, "Lights with a size").
// Lengths in any one unit. The two largest of d, ri, rj are subtracted first (their difference
// is exact in floating point: Sterbenz), so the sum does not cancel: coincident circles (d small)
// and a small trace on a large rim keep their digits (srefl_disc_overlap_fraction's float32 error
// fell from 3.5e-6 to 4.5e-7 with it). Twin: srefl::ref::disc_overlap_chord_offset.
// Error: float32 <= 1.3e-4 rel (of the smaller radius; 5e4 random crossing circles, r1/r2 1e-3 to
//   1e3); model 0 (exact); measured by HeaderErrors_GL.disc_overlap_chord_offset
#ifndef SREFL_DISC_OVERLAP_CHORD_OFFSET
#define SREFL_DISC_OVERLAP_CHORD_OFFSET
float srefl_disc_overlap_chord_offset(float d, float ri, float rj) {
    float num = d <= min(ri, rj) ? (ri - rj) * (ri + rj) + d * d
              : ri <= min(d, rj) ? (d - rj) * (d + rj) + ri * ri
                                 : d * d + ri * ri - rj * rj;
    return num / (2.0 * d);
}
#endif
