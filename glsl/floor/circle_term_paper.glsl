// The floor shader's disc term for the paper's method: the paper's closed form exists for
// horizontal discs only; tilted ones are evaluated exactly.
#ifndef SREFL_CIRCLE_TERM_PAPER
#define SREFL_CIRCLE_TERM_PAPER
#include "lib/circle_irradiance_paper.glsl"
#include "lib/circle_irradiance_exact.glsl"
float srefl_circle_term_paper(vec3 F, vec3 L, float I, vec3 P, vec3 n, float r, float R) {
    return abs(n.y) == 1.0 ? srefl_circle_irradiance_paper(F, L, I, P, n, r, R)
                           : srefl_circle_irradiance_exact(F, L, I, P, n, r, R);
}
#endif
