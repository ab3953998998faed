// srefl_path_legs: the two legs of a reflected path L -> S -> F that a blocker test takes
// (docs/physics.md "Occlusion"), each stopped short of S by SREFL_OCCLUSION_END_TRIM of its length.
//   L  the light (a light with a size: its center), F the receiver point
//   S  the reflection point as the srefl_*_reflection_point functions return it: (S, 1)
// Returns mat2x3(Sa, Sb): the legs are L-Sa and Sb-F. Why short of S: a blocker that meets the
// path only at S (the mirror listed twice, an object touching the mirror there) lies on S up to
// rounding, and rounding would decide. Twin: srefl::ref::path_legs (reference/occlusion.hpp; the
// trim is ref::kOcclusionEndTrim).
// Error: float32 <= 1.4e-7 of-scene (2e4 paths, the light and S within 2 of (0, 2, 0), F on the floor
//   within 4); model 0 (exact); measured by HeaderErrors_GL.path_legs
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_PATH_LEGS
#define SREFL_PATH_LEGS
#define SREFL_OCCLUSION_END_TRIM 1e-4
mat2x3 srefl_path_legs(vec3 L, vec4 S, vec3 F) {
    return mat2x3(mix(S.xyz, L, SREFL_OCCLUSION_END_TRIM), mix(S.xyz, F, SREFL_OCCLUSION_END_TRIM));
}
#endif
