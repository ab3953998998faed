// The occlusion hook's test against discs (docs/physics.md "Occlusion"): disc b at
// srefl_blocker[SREFL_HOST_BLOCKING_CIRCLE_AT + 2 b] = (P, r), [.. + 1] = (unit n, 0).
// Host inputs: SREFL_HOST_BLOCKING_CIRCLE_COUNT (1 to 32), SREFL_HOST_BLOCKING_CIRCLE_AT.
#include "lib/segment_meets_disc.glsl"

// Whether L-Sa or Sb-F crosses one of the discs whose bits `mask` sets.
bool srefl_blocked_by_circles(vec3 L, vec3 Sa, vec3 Sb, vec3 F, uint mask) {
    for (int b = 0; b < SREFL_HOST_BLOCKING_CIRCLE_COUNT; ++b) {
        if ((mask & (1u << uint(b))) == 0u) continue;
        vec4 P = srefl_blocker[SREFL_HOST_BLOCKING_CIRCLE_AT + 2 * b];
        vec3 n = srefl_blocker[SREFL_HOST_BLOCKING_CIRCLE_AT + 2 * b + 1].xyz;
        if (srefl_segment_meets_disc(L, Sa, P.xyz, n, P.w) || srefl_segment_meets_disc(Sb, F, P.xyz, n, P.w)) return true;
    }
    return false;
}
