// The occlusion hook's test against cylinders' side surfaces (docs/physics.md "Occlusion"):
// cylinder b at srefl_blocker[SREFL_HOST_BLOCKING_CYLINDER_AT + 2 b] = (C, r), [.. + 1] = (unit axis, h).
// Host inputs: SREFL_HOST_BLOCKING_CYLINDER_COUNT (1 to 32), SREFL_HOST_BLOCKING_CYLINDER_AT.
#include "lib/segment_meets_cylinder.glsl"

// Whether L-Sa or Sb-F meets the side surface of one of the cylinders whose bits `mask` sets.
bool srefl_blocked_by_cylinders(vec3 L, vec3 Sa, vec3 Sb, vec3 F, uint mask) {
    for (int b = 0; b < SREFL_HOST_BLOCKING_CYLINDER_COUNT; ++b) {
        if ((mask & (1u << uint(b))) == 0u) continue;
        vec4 C = srefl_blocker[SREFL_HOST_BLOCKING_CYLINDER_AT + 2 * b];
        vec4 a = srefl_blocker[SREFL_HOST_BLOCKING_CYLINDER_AT + 2 * b + 1];
        if (srefl_segment_meets_cylinder(L, Sa, C.xyz, a.xyz, C.w, a.w) ||
            srefl_segment_meets_cylinder(Sb, F, C.xyz, a.xyz, C.w, a.w))
            return true;
    }
    return false;
}
