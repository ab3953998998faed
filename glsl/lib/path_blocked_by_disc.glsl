// srefl_path_blocked_by_disc: whether a disc blocks the reflected path L -> S -> F (docs/physics.md
// "Occlusion"): one of the legs srefl_path_legs gives meets it (srefl_segment_meets_disc).
//   L  the light (a light with a size: its center), F the receiver point
//   S  the reflection point as the srefl_*_reflection_point functions return it: (S, 1); (0, 0),
//      no reflection point, is not blocked
//   P, n, r  the disc's center, unit normal and radius
// An app's occlusion is this call for each blocker of the kind, the mirror itself left out (docs/library.md,
// "Occlusion"). Twin: srefl::ref::path_blocked_by_disc (reference/occlusion.hpp).
// Error: float32 <= 5.0e-5 wrong (2e4 random paths about a tilted disc of radius 0.8); model 0
//   (exact); measured by HeaderErrors_GL.path_blocked_by_disc
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_PATH_BLOCKED_BY_DISC
#define SREFL_PATH_BLOCKED_BY_DISC
#include "lib/path_legs.glsl"
#include "lib/segment_meets_disc.glsl"
bool srefl_path_blocked_by_disc(vec3 L, vec4 S, vec3 F, vec3 P, vec3 n, float r) {
    if (S.w == 0.0) return false;
    mat2x3 legs = srefl_path_legs(L, S, F);
    return srefl_segment_meets_disc(L, legs[0], P, n, r) || srefl_segment_meets_disc(legs[1], F, P, n, r);
}
#endif
