// srefl_path_blocked_by_sphere: whether a sphere blocks the reflected path L -> S -> F (docs/physics.md
// "Occlusion"): one of the legs srefl_path_legs gives meets it (srefl_segment_meets_sphere).
//   L  the light (a light with a size: its center), F the receiver point
//   S  the reflection point as the srefl_*_reflection_point functions return it: (S, 1); (0, 0),
//      no reflection point, is not blocked
//   C, r  the sphere's center and radius
// An app's occlusion is this call for each blocker of the kind, the mirror itself left out (docs/library.md,
// "Occlusion"). Twin: srefl::ref::path_blocked_by_sphere (reference/occlusion.hpp).
// Error: float32 <= 5.0e-5 wrong (one in 2e4 random paths about a sphere of radius 0.6: none measured); model 0 (exact);
//   measured by HeaderErrors_GL.path_blocked_by_sphere
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_PATH_BLOCKED_BY_SPHERE
#define SREFL_PATH_BLOCKED_BY_SPHERE
#include "lib/path_legs.glsl"
#include "lib/segment_meets_sphere.glsl"
bool srefl_path_blocked_by_sphere(vec3 L, vec4 S, vec3 F, vec3 C, float r) {
    if (S.w == 0.0) return false;
    mat2x3 legs = srefl_path_legs(L, S, F);
    return srefl_segment_meets_sphere(L, legs[0], C, r) || srefl_segment_meets_sphere(legs[1], F, C, r);
}
#endif
