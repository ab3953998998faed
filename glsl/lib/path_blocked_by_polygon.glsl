// srefl_path_blocked_by_polygon: whether a polygon blocks the reflected path L -> S -> F (docs/physics.md
// "Occlusion"): one of the legs srefl_path_legs gives meets it (srefl_segment_meets_polygon).
//   L  the light (a light with a size: its center), F the receiver point
//   S  the reflection point as the srefl_*_reflection_point functions return it: (S, 1); (0, 0),
//      no reflection point, is not blocked
//   P, n, V, count  the polygon as srefl_segment_meets_polygon takes it (srefl::pack_polygon packs it)
// An app's occlusion is this call for each blocker of the kind, the mirror itself left out (docs/library.md,
// "Occlusion"). Twin: srefl::ref::path_blocked_by_polygon (reference/occlusion.hpp).
// Error: float32 <= 5.0e-5 wrong (2e4 random paths about a square of side 1.2); model 0 (exact);
//   measured by HeaderErrors_GL.path_blocked_by_polygon
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_PATH_BLOCKED_BY_POLYGON
#define SREFL_PATH_BLOCKED_BY_POLYGON
#include "lib/path_legs.glsl"
#include "lib/segment_meets_polygon.glsl"
bool srefl_path_blocked_by_polygon(vec3 L, vec4 S, vec3 F, vec3 P, vec3 n, vec4 V[16], int count) {
    if (S.w == 0.0) return false;
    mat2x3 legs = srefl_path_legs(L, S, F);
    return srefl_segment_meets_polygon(L, legs[0], P, n, V, count) || srefl_segment_meets_polygon(legs[1], F, P, n, V, count);
}
#endif
