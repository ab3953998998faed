// The floor shader's occlusion hook (declared in glsl/floor/occlusion_hook.glsl): a lit term is
// dropped where its path L -> S -> F meets another object (docs/physics.md "Occlusion"). The
// host compiles in the segment tests of the blocker kinds some term has (glsl/floor/blocking_*.glsl).
// Host inputs:
//   SREFL_HOST_BLOCKER_TESTS(L, Sa, Sb, F, m)  whether L-Sa or Sb-F meets a blocker of the mask m (uvec4)

// Each leg stops short of S by this share of its length: a blocker that meets the path only at S
// (the mirror listed twice, an object touching the mirror there) lies on S up to rounding, and
// rounding would decide. Twin: ref::kOcclusionEndTrim (reference/occlusion.hpp).
#define SREFL_OCCLUSION_END_TRIM 1e-4

float srefl_floor_unblocked(float e, vec3 L, vec4 S, vec3 F, int term) {
    if (!(e > 0.0) || S.w == 0.0) return e;
    uvec4 m = srefl_term_blockers[term];
    vec3 Sa = mix(S.xyz, L, SREFL_OCCLUSION_END_TRIM), Sb = mix(S.xyz, F, SREFL_OCCLUSION_END_TRIM);
    return SREFL_HOST_BLOCKER_TESTS(L, Sa, Sb, F, m) ? 0.0 : e;
}
