// The floor shader's horizontal discs. The host computes every light x disc pair's characteristic
// points once (in double: ref::circle_patch_paper and ref::mirror_virtual_light) into
// SreflCirclePairs; per fragment the paper's test is then one squared distance
// (srefl_circle_irradiance_patch). For a horizontal disc that circle is the exact lit region
// (docs/physics.md), so both methods take this path. The host sorts the horizontal discs first;
// tilted ones (no closed form) take the inverse test. Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_LIGHT_COUNT               lights, >= 1
//   SREFL_HOST_HORIZONTAL_CIRCLE_COUNT   the horizontal circles (the first ones), >= 1 here
//   SREFL_HOST_CIRCLE_PATCH_UNBLOCKED(F, L, Lv, light, k, e)  the term e of disc k (virtual light
//                                        Lv) as it reaches F: e, or 0 where its path is blocked
//   SREFL_HOST_BINDING_CIRCLE_PAIRS      SreflCirclePairs' binding (host/shader_interface.hpp)
//   SREFL_HOST_UNIFORM_BLOCK(b)          the target's std140 block declaration

#include "floor/floor_term.glsl"
SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_CIRCLE_PAIRS) SreflCirclePairs {
    // [2 p]: (xs, zs, r1, unused); [2 p + 1]: (L'.xyz, R I); p = light x SREFL_HOST_HORIZONTAL_CIRCLE_COUNT + circle
    vec4 srefl_circle_pair[2 * SREFL_HOST_LIGHT_COUNT * SREFL_HOST_HORIZONTAL_CIRCLE_COUNT];
};

// (E, how many of the horizontal discs light F) for the light L of index `light`.
vec3 srefl_floor_circle_patches(vec3 F, vec3 L, int light) {
    vec3 E = vec3(0.0);
    for (int k = 0; k < SREFL_HOST_HORIZONTAL_CIRCLE_COUNT; ++k) {
        int p = 2 * (light * SREFL_HOST_HORIZONTAL_CIRCLE_COUNT + k);
        float e = srefl_circle_irradiance_patch(F, srefl_circle_pair[p].xyz, srefl_circle_pair[p + 1].xyz,
                                                srefl_circle_pair[p + 1].w);
        e = SREFL_HOST_CIRCLE_PATCH_UNBLOCKED(F, L, srefl_circle_pair[p + 1].xyz, light, k, e);
        E += srefl_floor_term(e, light, k);
    }
    return E;
}
