// srefl_circle_irradiance_paper: E(F) of a horizontal mirror disc by the paper's forward test
// (paper eq. 2-3; docs/physics.md, "Two ways to evaluate it per fragment", 1.).
//   F  the floor point; L the light, I its intensity [W/sr]
//   P  the disc's center, r its radius, R its reflectance in [0, 1]
// Returns R I cos(theta)/|F - L'|^2 [W/m^2] inside the patch circle of eq. 2-3, else 0.
// It takes no normal on purpose: the paper's closed form holds for a horizontal disc only, so
// the disc is horizontal by construction (n = (0, -1, 0); both faces mirror, so the sign is moot).
// A tilted disc has no such form: use srefl_circle_irradiance_exact. Identical to the exact
// function for a horizontal disc in exact arithmetic; in float32 it degrades as h = d - yl -> 0
// (see srefl_circle_patch_paper). Per fragment it recomputes the characteristic points: where
// L and P are the same for many fragments, compute them once and call
// srefl_circle_irradiance_patch (the project's floor shader does). The floor's form of
// srefl_circle_irradiance_paper_at (F.y = 0, N = (0, 1, 0)).
// Error: float32 <= 1.6e-7 rel-L1 (64^2 floor maps over the lit patch and a tenth around,
//   horizontal disc, the light 0.05 d to 0.95 d under its plane); model 0 (exact for a horizontal
//   disc); measured by HeaderErrors_GL.circle_irradiance_paper
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_CIRCLE_IRRADIANCE_PAPER
#define SREFL_CIRCLE_IRRADIANCE_PAPER
#include "lib/circle_irradiance_paper_at.glsl"
float srefl_circle_irradiance_paper(vec3 F, vec3 L, float I, vec3 P, float r, float R) {
    return srefl_circle_irradiance_paper_at(F, vec3(0.0, 1.0, 0.0), L, I, P, r, R);
}
#endif
