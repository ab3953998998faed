// srefl_sphere_reflection_point: the reflection point S on a mirror sphere of the light at L seen
// from F (docs/physics.md "Physically exact", Alhazen's problem; "Occlusion" tests the path
// L -> S -> F). The solver is the irradiance's own, srefl_alhazen_reflection_normal, in the plane
// of L, C and F, with the same frame as srefl_sphere_irradiance_exact_at.
//   F  the receiver point; L the light
//   C  the sphere's center, r its radius [scene units]
// Returns (S, 1); (0, 0) where there is none (F in the shadow, F or L inside the sphere).
// Steps: SREFL_SPHERE_IRRADIANCE_EXACT_STEPS, as the
// irradiance (one option for both). Twin: ref::sphere_reflection_point (reference/sphere.hpp).
// Error: float32 <= 2.0e-7 of-scene (2e4 random spheres, the light 1.01 r to 20 r and the receiver
//   to 100 r from the center; where both find one); model 0 (exact);
//   measured by HeaderErrors_GL.sphere_reflection_point
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_SPHERE_REFLECTION_POINT
#define SREFL_SPHERE_REFLECTION_POINT
#include "lib/alhazen_reflection_normal.glsl"
vec4 srefl_sphere_reflection_point(vec3 F, vec3 L, vec3 C, float r) {
    vec3 V = L - C, w = F - C;
    vec3 ex = V / length(V);
    float fx = dot(w, ex);
    vec3 e = w - fx * ex;
    float fy = length(e);
    vec3 ey = e * inversesqrt(max(fy * fy, 1e-30));  // fy = 0: on the axis, alpha = 0, unused
    vec2 m = srefl_alhazen_reflection_normal(length(V), vec2(fx, fy), r);  // (0, 0): no reflection
    return dot(m, m) > 0.0 ? vec4(C + r * (m.x * ex + m.y * ey), 1.0) : vec4(0.0);
}
#endif
