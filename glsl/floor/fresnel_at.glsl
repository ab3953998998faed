// The Fresnel factor of a curved mirror's term at its solved reflection point (the sphere's and the
// cylinder's): glsl/floor/fresnel.glsl.
#ifndef SREFL_FLOOR_FRESNEL_AT
#define SREFL_FLOOR_FRESNEL_AT
#include "floor/fresnel.glsl"
// A curved mirror: S (xyz; w = 1 where found) and the unit normal m there: cos(theta) = m.(L - S)/|L - S|.
float srefl_floor_fresnel_at(float e, vec3 L, vec4 S, vec3 m, int i) {
    if (!(e > 0.0) || S.w == 0.0) return e;
    vec3 d = L - S.xyz;
    return e * SREFL_HOST_FRESNEL(srefl_fresnel[i], clamp(abs(dot(m, d)) / length(d), 0.0, 1.0));
}
#endif
