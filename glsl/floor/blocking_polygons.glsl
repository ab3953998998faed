// The occlusion hook's test against convex polygons (docs/physics.md "Occlusion"): polygon b's
// 18 vec4 from srefl_blocker[SREFL_HOST_BLOCKING_POLYGON_AT + 18 b]: its 16 vertices (xyz,
// unused ones zero), (P, vertex count), (unit n, 0).
// Host inputs: SREFL_HOST_BLOCKING_POLYGON_COUNT (1 to 32), SREFL_HOST_BLOCKING_POLYGON_AT.
#include "lib/segment_meets_polygon.glsl"

// Whether L-Sa or Sb-F crosses one of the polygons whose bits `mask` sets.
bool srefl_blocked_by_polygons(vec3 L, vec3 Sa, vec3 Sb, vec3 F, uint mask) {
    for (int b = 0; b < SREFL_HOST_BLOCKING_POLYGON_COUNT; ++b) {
        if ((mask & (1u << uint(b))) == 0u) continue;
        int at = SREFL_HOST_BLOCKING_POLYGON_AT + 18 * b;
        vec4 V[16];
        for (int i = 0; i < 16; ++i) V[i] = srefl_blocker[at + i];
        vec4 P = srefl_blocker[at + 16];
        vec3 n = srefl_blocker[at + 17].xyz;
        int count = int(P.w);
        if (srefl_segment_meets_polygon(L, Sa, P.xyz, n, V, count) || srefl_segment_meets_polygon(Sb, F, P.xyz, n, V, count))
            return true;
    }
    return false;
}
