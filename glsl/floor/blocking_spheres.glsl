// The occlusion hook's test against spheres (docs/physics.md "Occlusion"): sphere b at
// srefl_blocker[SREFL_HOST_BLOCKING_SPHERE_AT + b] = (C, r).
// Host inputs: SREFL_HOST_BLOCKING_SPHERE_COUNT (1 to 32), SREFL_HOST_BLOCKING_SPHERE_AT.
#include "lib/segment_meets_sphere.glsl"

// Whether L-Sa or Sb-F enters one of the spheres whose bits `mask` sets.
bool srefl_blocked_by_spheres(vec3 L, vec3 Sa, vec3 Sb, vec3 F, uint mask) {
    for (int b = 0; b < SREFL_HOST_BLOCKING_SPHERE_COUNT; ++b) {
        if ((mask & (1u << uint(b))) == 0u) continue;
        vec4 C = srefl_blocker[SREFL_HOST_BLOCKING_SPHERE_AT + b];
        if (srefl_segment_meets_sphere(L, Sa, C.xyz, C.w) || srefl_segment_meets_sphere(Sb, F, C.xyz, C.w)) return true;
    }
    return false;
}
