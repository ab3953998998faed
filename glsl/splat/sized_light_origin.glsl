// srefl_sized_light_origin: where a photon of direction d leaves a light with a size (the brute
// force, splat/photons.comp.glsl, its origin from the host): a point of the light's sphere whose outward normal
// m is cosine-distributed about d, so that m's projection across d is uniform over the unit disc
// (the sphere's power in direction d comes from its disc seen along d, Le pi rho^2).
//   xi   two uniforms in [0, 1)
//   L    the light's center; rho its radius (scene units); d the photon's unit direction
// m = normalize(d + s), s uniform on the unit sphere, is cosine-distributed about d: the points
// d + s lie on the unit sphere about d, which passes through the origin; the one at angle theta
// from d is 2 cos(theta) away and its surface meets the ray at angle theta, so dA = 4 cos(theta)
// dOmega. No trigonometry beyond the uniform point's azimuth, no basis across d.
#include "splat/cone_direction.glsl"
#ifndef SREFL_SIZED_LIGHT_ORIGIN
#define SREFL_SIZED_LIGHT_ORIGIN
vec3 srefl_sized_light_origin(vec2 xi, vec3 L, float rho, vec3 d) {
    vec3 s = srefl_cone_direction(xi, vec3(0.0, 0.0, 1.0), vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0), 2.0);
    vec3 m = d + s;
    float len2 = dot(m, m);
    // s = -d (measure zero, or float rounding near it): the normal d itself keeps x on the sphere.
    m = len2 > 1e-12 ? m * inversesqrt(len2) : d;
    return L + rho * m;
}
#endif
