// The project's floor shader, part for mirror discs: their uniforms and their sum.
// Compiled in only when the scene has discs. The host defines SREFL_CIRCLE_COUNT (>= 1),
// SREFL_CIRCLE_FIRST_EXACT (the discs before it, the horizontal ones, are summed by
// SREFL_CIRCLE_PATCH_TERMS from their precomputed characteristic points, glsl/floor/circle_patches.glsl)
// and puts the files of the functions it uses before this one. Positions are relative to the
// floor map's origin (see map.frag.glsl), so float32 keeps its digits for far-off scenes.

SREFL_UNIFORM_BLOCK(1) SreflCircles {
    vec4 srefl_circle_center[SREFL_CIRCLE_COUNT];  // xyz: P, w: r
    vec4 srefl_circle_normal[SREFL_CIRCLE_COUNT];  // xyz: unit n, w: R
};

// (E, how many discs light F): the count lets the map pass see one patch's edge inside another.
// light: the light's index, for the per-pair data of the paper's method.
vec2 srefl_floor_circles(vec3 F, vec3 L, float I, int light) {
    vec2 E = SREFL_CIRCLE_PATCH_TERMS(F, light);
#if SREFL_CIRCLE_FIRST_EXACT < SREFL_CIRCLE_COUNT
    for (int k = SREFL_CIRCLE_FIRST_EXACT; k < SREFL_CIRCLE_COUNT; ++k) {
        float e = srefl_circle_irradiance_exact(F, L, I, srefl_circle_center[k].xyz, srefl_circle_normal[k].xyz,
                                                srefl_circle_center[k].w, srefl_circle_normal[k].w);
        E += vec2(e, e > 0.0 ? 1.0 : 0.0);
    }
#endif
    return E;
}
