// The Fresnel factor of a flat mirror's term (disc, polygon): glsl/floor/fresnel.glsl.
#ifndef SREFL_FLOOR_FRESNEL_FLAT
#define SREFL_FLOOR_FRESNEL_FLAT
#include "lib/mirror_virtual_light.glsl"
#include "floor/fresnel.glsl"
// A flat mirror through P with unit normal n: cos(theta) = |n.(F - L')|/|F - L'|, L' the virtual
// light (no solve: exact per fragment).
float srefl_floor_fresnel_virtual(float e, vec3 F, vec3 Lv, vec3 n, int i) {
    if (!(e > 0.0)) return e;
    vec3 d = F - Lv;
    return e * SREFL_HOST_FRESNEL(srefl_fresnel[i], abs(dot(n, d)) / length(d));
}
float srefl_floor_fresnel_flat(float e, vec3 F, vec3 L, vec3 P, vec3 n, int i) {
    return e > 0.0 ? srefl_floor_fresnel_virtual(e, F, srefl_mirror_virtual_light(L, P, n), n, i) : e;
}
#endif
