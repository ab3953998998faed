// The floor shader's occlusion block (docs/physics.md "Occlusion"): per term (light x drawn
// mirror) the mask of the objects that may stand in its paths, and those objects. Compiled in
// only where some object may block another's light. Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_OCCLUSION_TERMS    terms: SREFL_HOST_LIGHT_COUNT x the drawn mirrors
//   SREFL_HOST_BLOCKER_VEC4S      the blockers' vec4s, >= 1
//   SREFL_HOST_BINDING_OCCLUSION  SreflOcclusion's binding (host/shader_interface.hpp)

SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_OCCLUSION) SreflOcclusion {
    // term = light x (drawn mirrors) + mirror, the mirrors counted by kind in the draw order;
    // bit b of x, y, z, w: blocker b of the first, second, third, fourth blocker kind
    // (glsl/floor/blocking_*.glsl) may meet the term's paths
    uvec4 srefl_term_blockers[SREFL_HOST_OCCLUSION_TERMS];
    // the blockers, each kind's from its SREFL_HOST_BLOCKING_<KIND>_AT (glsl/floor/blocking_*.glsl)
    vec4 srefl_blocker[SREFL_HOST_BLOCKER_VEC4S];
};
