// The project's floor shader, part for mirror discs: their uniforms and their sum.
// Compiled in only when the scene has discs. The host defines SREFL_CIRCLE_COUNT (>= 1) and
// SREFL_METHOD (SREFL_METHOD_PAPER or SREFL_METHOD_EXACT), and positions are relative to the
// floor map's origin (see map.frag.glsl), so float32 keeps its digits for far-off scenes.
#include "lib/circle_irradiance_exact.glsl"
#if SREFL_METHOD == SREFL_METHOD_PAPER
#include "lib/circle_irradiance_paper.glsl"
#endif

SREFL_UNIFORM_BLOCK(1) SreflCircles {
    vec4 srefl_circle_center[SREFL_CIRCLE_COUNT];  // xyz: P, w: r
    vec4 srefl_circle_normal[SREFL_CIRCLE_COUNT];  // xyz: unit n, w: R
};

float srefl_floor_circles(vec3 F, vec3 L, float I) {
    float E = 0.0;
    for (int k = 0; k < SREFL_CIRCLE_COUNT; ++k) {
        vec3 P = srefl_circle_center[k].xyz;
        vec3 n = srefl_circle_normal[k].xyz;
        float r = srefl_circle_center[k].w;
        float R = srefl_circle_normal[k].w;
#if SREFL_METHOD == SREFL_METHOD_PAPER
        // The paper's closed form exists for horizontal discs only; tilted ones are exact.
        E += abs(n.y) == 1.0 ? srefl_circle_irradiance_paper(F, L, I, P, n, r, R)
                             : srefl_circle_irradiance_exact(F, L, I, P, n, r, R);
#else
        E += srefl_circle_irradiance_exact(F, L, I, P, n, r, R);
#endif
    }
    return E;
}
