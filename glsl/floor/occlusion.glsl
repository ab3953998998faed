// The floor shader's occlusion hook (declared in glsl/floor/occlusion_hook.glsl): a lit term is
// dropped where its path L -> S -> F meets another object (docs/physics.md "Occlusion"). The
// host compiles in the segment tests of the blocker kinds some term has (glsl/floor/blocking_*.glsl).
// Host inputs:
//   SREFL_HOST_BLOCKER_TESTS(L, Sa, Sb, F, m)  whether L-Sa or Sb-F meets a blocker of the mask m (uvec4)

// Each leg stops short of S (srefl_path_legs says why).
#include "lib/path_legs.glsl"

float srefl_floor_unblocked(float e, vec3 L, vec4 S, vec3 F, int term) {
    if (!(e > 0.0) || S.w == 0.0) return e;
    uvec4 m = srefl_term_blockers[term];
    mat2x3 legs = srefl_path_legs(L, S, F);
    return SREFL_HOST_BLOCKER_TESTS(L, legs[0], legs[1], F, m) ? 0.0 : e;
}
