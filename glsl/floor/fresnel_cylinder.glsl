// The Fresnel factor of a cylinder's term: glsl/floor/fresnel.glsl.
#ifndef SREFL_FLOOR_FRESNEL_CYLINDER
#define SREFL_FLOOR_FRESNEL_CYLINDER
#include "lib/cylinder_reflection_point.glsl"
#include "floor/fresnel_at.glsl"
// An inner (concave) face's path: its own S, known to the caller (floor/cylinders.glsl).
float srefl_floor_fresnel_cylinder_path(float e, vec3 L, vec3 S, vec3 C, vec3 axis, int i) {
    vec3 w = S - C;
    return srefl_floor_fresnel_at(e, L, vec4(S, 1.0), normalize(w - dot(w, axis) * axis), i);
}
float srefl_floor_fresnel_cylinder(float e, vec3 F, vec3 L, vec3 C, vec3 axis, float r, float h, int i) {
    if (!(e > 0.0)) return e;
    vec4 S = srefl_cylinder_reflection_point(F, L, C, axis, r, h);
    vec3 w = S.xyz - C;
    return srefl_floor_fresnel_at(e, L, S, normalize(w - dot(w, axis) * axis), i);
}
#endif
