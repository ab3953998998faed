// The project's floor shader, part for mirror discs: their uniforms and their sum.
// Compiled in only when the scene has discs. The host defines SREFL_CIRCLE_COUNT (>= 1) and
// SREFL_CIRCLE_TERM, the method's function (srefl_circle_irradiance_exact or
// srefl_circle_term_paper), whose file it puts before this one; positions are relative to the
// floor map's origin (see map.frag.glsl), so float32 keeps its digits for far-off scenes.

SREFL_UNIFORM_BLOCK(1) SreflCircles {
    vec4 srefl_circle_center[SREFL_CIRCLE_COUNT];  // xyz: P, w: r
    vec4 srefl_circle_normal[SREFL_CIRCLE_COUNT];  // xyz: unit n, w: R
};

// (E, how many discs light F): the count lets the map pass see one patch's edge inside another.
vec2 srefl_floor_circles(vec3 F, vec3 L, float I) {
    vec2 E = vec2(0.0);
    for (int k = 0; k < SREFL_CIRCLE_COUNT; ++k) {
        float e = SREFL_CIRCLE_TERM(F, L, I, srefl_circle_center[k].xyz, srefl_circle_normal[k].xyz,
                                    srefl_circle_center[k].w, srefl_circle_normal[k].w);
        E += vec2(e, e > 0.0 ? 1.0 : 0.0);
    }
    return E;
}
