// srefl_circle_coverage_paper: the paper's forward test: is floor point F in the patch circle?
//   F  the floor point; L the light; P the disc's center, r its radius (horizontal disc)
// Returns 1.0 inside the circle of srefl_circle_patch_paper, else 0.0. Squared lengths compared.
// Error: float32 <= 1.3e-7 band (96^2 floor maps over the patch, horizontal disc, the light 0.05 d
//   to 0.95 d under its plane); model 0 (exact for a horizontal disc);
//   measured by HeaderErrors_GL.circle_coverage_paper
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_CIRCLE_COVERAGE_PAPER
#define SREFL_CIRCLE_COVERAGE_PAPER
#include "lib/circle_patch_paper.glsl"
float srefl_circle_coverage_paper(vec3 F, vec3 L, vec3 P, float r) {
    vec3 spot = srefl_circle_patch_paper(L, P, r);  // not "patch": a reserved word
    vec2 q = F.xz - spot.xy;
    return (dot(q, q) <= spot.z * spot.z && spot.z > 0.0) ? 1.0 : 0.0;
}
#endif
