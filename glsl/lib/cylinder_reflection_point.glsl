// srefl_cylinder_reflection_point: the reflection point S on the outer side surface of a mirror
// cylinder of the light at L seen from F (docs/physics.md "Cylinder"; "Occlusion" tests the path
// L -> S -> F): the in-plane solver of the cross-section (srefl_alhazen_reflection_normal), then
// the axial unfolding S_a = L_a + (F_a - L_a) s_perp/(s_perp + t_perp), as
// srefl_cylinder_irradiance_exact_at.
//   F     the receiver point; L the light
//   C     the center of the axis, axis its unit direction, r the radius, h the height [scene units]
// Returns (S, 1); (0, 0) where there is none: no point of the cross-section seen from both
// L_perp and F_perp, or |S_a| > h/2.
// Twin: ref::cylinder_reflection_point (reference/cylinder.hpp).
// Error: float32 <= 4.5e-7 of-scene (2e4 random cylinders, the light 1.01 r to 20 r and the
//   receiver to 100 r from the axis; where both find one); model 0 (exact);
//   measured by HeaderErrors_GL.cylinder_reflection_point
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_CYLINDER_REFLECTION_POINT
#define SREFL_CYLINDER_REFLECTION_POINT
#include "lib/alhazen_reflection_normal.glsl"
vec4 srefl_cylinder_reflection_point(vec3 F, vec3 L, vec3 C, vec3 axis, float r, float h) {
    vec3 V = L - C, w = F - C;
    float La = dot(V, axis), Fa = dot(w, axis);
    vec3 Vp = V - La * axis, wp = w - Fa * axis;
    float a = length(Vp);
    vec3 ex = Vp / max(a, 1e-30);  // a = 0: the light on the axis, not seen (a <= r)
    float fx = dot(wp, ex);
    vec3 e = wp - fx * ex;
    float fy = length(e);
    vec3 ey = e * inversesqrt(max(fy * fy, 1e-30));  // fy = 0: alpha = 0, ey unused
    vec2 m = srefl_alhazen_reflection_normal(a, vec2(fx, fy), r);  // (0, 0): no reflection
    float sp = length(vec2(a - r * m.x, -r * m.y));                // s_perp
    float tp = length(vec2(fx - r * m.x, fy - r * m.y));           // t_perp
    float Sa = La + (Fa - La) * sp / max(sp + tp, 1e-30);
    bool found = dot(m, m) > 0.0 && abs(Sa) <= 0.5 * h;
    return found ? vec4(C + r * (m.x * ex + m.y * ey) + Sa * axis, 1.0) : vec4(0.0);
}
#endif
