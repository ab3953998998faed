// The project's floor shader, part for mirror discs: their uniforms and their sum.
// Compiled in only when the scene has discs; the host puts the files of the functions it uses
// before this one. Positions are relative to the floor map's origin (see map.frag.glsl), so
// float32 keeps its digits for far-off scenes. Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_CIRCLE_COUNT              circles drawn, >= 1
//   SREFL_HOST_HORIZONTAL_CIRCLE_COUNT   the first ones, horizontal, summed by SREFL_HOST_CIRCLE_PATCH_TERMS
//                                        from their characteristic points (glsl/floor/circle_patches.glsl)
//   SREFL_HOST_CIRCLE_PATCH_TERMS(F, L, light)  their (E, lit count), or vec2(0.0) when there are none
//   SREFL_HOST_CIRCLE_TERM(F, L, I, light, k)  E of the others' disc k: the exact inverse test
//                                        (point lights) or the closed form of lights with a size
//   SREFL_HOST_CIRCLE_NEAR(F, L, I, light, k, e)  defined where the term is a rim form: false
//                                        where it need not run, e then its value (floor/circle_band.glsl)
//   SREFL_HOST_CIRCLE_BAND(near)         with it: the test's use, (near); a cost measurement may force it
//   SREFL_HOST_CIRCLE_UNBLOCKED(F, L, light, k, e)  the term e of disc k as it reaches F: e itself,
//                                        or 0 where another object stands in its path
//   SREFL_HOST_BINDING_CIRCLES           SreflCircles' binding (host/shader_interface.hpp)

#include "floor/floor_term.glsl"
SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_CIRCLES) SreflCircles {
    vec4 srefl_circle_center[SREFL_HOST_CIRCLE_COUNT];  // xyz: P, w: r
    vec4 srefl_circle_normal[SREFL_HOST_CIRCLE_COUNT];  // xyz: unit n, w: R
};

// (E, how many discs light F, which: floor/floor_term.glsl): they let the map pass see one patch's edge inside another.
// light: the light's index, for the per-pair data of the paper's method.
vec3 srefl_floor_circles(vec3 F, vec3 L, float I, int light) {
    vec3 E = SREFL_HOST_CIRCLE_PATCH_TERMS(F, L, light);
#if SREFL_HOST_HORIZONTAL_CIRCLE_COUNT + 1 == SREFL_HOST_CIRCLE_COUNT
    {  // one trip written out (floor/reflected.glsl says why)
        const int k = SREFL_HOST_HORIZONTAL_CIRCLE_COUNT;
#elif SREFL_HOST_HORIZONTAL_CIRCLE_COUNT < SREFL_HOST_CIRCLE_COUNT
    for (int k = SREFL_HOST_HORIZONTAL_CIRCLE_COUNT; k < SREFL_HOST_CIRCLE_COUNT; ++k) {
#endif
#if SREFL_HOST_HORIZONTAL_CIRCLE_COUNT < SREFL_HOST_CIRCLE_COUNT
#ifdef SREFL_HOST_CIRCLE_NEAR
        float e;
        if (SREFL_HOST_CIRCLE_BAND(SREFL_HOST_CIRCLE_NEAR(F, L, I, light, k, e))) e = SREFL_HOST_CIRCLE_TERM(F, L, I, light, k);
#else
        float e = SREFL_HOST_CIRCLE_TERM(F, L, I, light, k);
#endif
        e = SREFL_HOST_CIRCLE_UNBLOCKED(F, L, light, k, e);
        E += srefl_floor_term(e, light, k);
    }
#endif
    return E;
}
