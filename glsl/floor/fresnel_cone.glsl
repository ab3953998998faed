// The Fresnel factor of a cone's term: glsl/floor/fresnel.glsl. The outward normal at S on the
// frustum is (u - k axis)/sqrt(1 + k^2), u the unit radial direction of S and k = (r1 - r0)/h
// (docs/physics.md "Cones"): constant along the generator through S.
#ifndef SREFL_FLOOR_FRESNEL_CONE
#define SREFL_FLOOR_FRESNEL_CONE
#include "lib/cone_reflection_point.glsl"
#include "floor/fresnel_at.glsl"
float srefl_floor_fresnel_cone(float e, vec3 F, vec3 L, vec3 C, vec3 axis, float r0, float r1, float h, int i) {
    if (!(e > 0.0)) return e;
    vec4 S = srefl_cone_reflection_point(F, L, C, axis, r0, r1, h);
    vec3 w = S.xyz - C;
    vec3 u = normalize(w - dot(w, axis) * axis);
    return srefl_floor_fresnel_at(e, L, S, normalize(u - ((r1 - r0) / h) * axis), i);
}
#endif
