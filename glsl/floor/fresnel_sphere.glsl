// The Fresnel factor of a sphere's term: glsl/floor/fresnel.glsl.
#ifndef SREFL_FLOOR_FRESNEL_SPHERE
#define SREFL_FLOOR_FRESNEL_SPHERE
#include "lib/sphere_reflection_point.glsl"
#include "floor/fresnel_at.glsl"
float srefl_floor_fresnel_sphere(float e, vec3 F, vec3 L, vec3 C, float r, int i) {
    if (!(e > 0.0)) return e;
    vec4 S = srefl_sphere_reflection_point(F, L, C, r);
    return srefl_floor_fresnel_at(e, L, S, (S.xyz - C) / r, i);
}
#endif
