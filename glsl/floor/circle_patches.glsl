// The floor shader's horizontal discs. The host computes every light x disc pair's characteristic
// points once (in double: ref::circle_patch_paper and ref::mirror_virtual_light) into
// SreflCirclePairs; per fragment the paper's test is then one squared distance
// (srefl_circle_irradiance_patch). For a horizontal disc that circle is the exact lit region
// (docs/physics.md), so both methods take this path. The host sorts the horizontal discs first and
// defines SREFL_CIRCLE_FIRST_EXACT, their count; tilted ones (no closed form) take the inverse test.

SREFL_UNIFORM_BLOCK(5) SreflCirclePairs {
    // [2 p]: (xs, zs, r1, unused); [2 p + 1]: (L'.xyz, R I); p = light x SREFL_CIRCLE_FIRST_EXACT + disc
    vec4 srefl_circle_pair[2 * SREFL_LIGHT_COUNT * SREFL_CIRCLE_FIRST_EXACT];
};

// (E, how many of the horizontal discs light F) for the light of index `light`.
vec2 srefl_floor_circle_patches(vec3 F, int light) {
    vec2 E = vec2(0.0);
    for (int k = 0; k < SREFL_CIRCLE_FIRST_EXACT; ++k) {
        int p = 2 * (light * SREFL_CIRCLE_FIRST_EXACT + k);
        float e = srefl_circle_irradiance_patch(F, srefl_circle_pair[p].xyz, srefl_circle_pair[p + 1].xyz,
                                                srefl_circle_pair[p + 1].w);
        E += vec2(e, e > 0.0 ? 1.0 : 0.0);
    }
    return E;
}
