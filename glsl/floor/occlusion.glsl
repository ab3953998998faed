// The floor shader's occlusion hook (declared in glsl/floor/occlusion_hook.glsl): a lit term is
// dropped where its path L -> S -> F meets another object (docs/physics.md "Occlusion"). The
// host compiles in the segment tests of the blocker kinds some term has (glsl/floor/blocking_*.glsl).
// Host inputs:
//   SREFL_HOST_BLOCKER_TESTS(L, S, F, m)  whether L-S or S-F meets a blocker of the mask m (uvec4)

float srefl_floor_unblocked(float e, vec3 L, vec4 S, vec3 F, int term) {
    if (!(e > 0.0) || S.w == 0.0) return e;
    uvec4 m = srefl_term_blockers[term];
    return SREFL_HOST_BLOCKER_TESTS(L, S.xyz, F, m) ? 0.0 : e;
}
