// srefl_path_blocked_by_cylinder: whether a cylinder blocks the reflected path L -> S -> F (docs/physics.md
// "Occlusion"): one of the legs srefl_path_legs gives meets it (srefl_segment_meets_cylinder).
//   L  the light (a light with a size: its center), F the receiver point
//   S  the reflection point as the srefl_*_reflection_point functions return it: (S, 1); (0, 0),
//      no reflection point, is not blocked
//   C, axis, r, h  the cylinder's center, unit axis, radius and height
// An app's occlusion is this call for each blocker of the kind, the mirror itself left out (docs/library.md,
// "Occlusion"). Twin: srefl::ref::path_blocked_by_cylinder (reference/occlusion.hpp).
// Error: float32 <= 5.0e-5 wrong (2e4 random paths about a cylinder of radius 0.5); model 0
//   (exact); measured by HeaderErrors_GL.path_blocked_by_cylinder
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_PATH_BLOCKED_BY_CYLINDER
#define SREFL_PATH_BLOCKED_BY_CYLINDER
#include "lib/path_legs.glsl"
#include "lib/segment_meets_cylinder.glsl"
bool srefl_path_blocked_by_cylinder(vec3 L, vec4 S, vec3 F, vec3 C, vec3 axis, float r, float h) {
    if (S.w == 0.0) return false;
    mat2x3 legs = srefl_path_legs(L, S, F);
    return srefl_segment_meets_cylinder(L, legs[0], C, axis, r, h) || srefl_segment_meets_cylinder(legs[1], F, C, axis, r, h);
}
#endif
