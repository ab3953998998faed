// srefl_cone_direction: a direction uniform over the solid angle of a cone (the brute force's
// photons, docs/physics.md "Brute force"; the same map as host/reference/photon_tracer.cpp).
//   xi     two uniforms in [0, 1)
//   axis   the cone's unit axis; e1, e2 unit, perpendicular to it and to each other
//   one_minus_cos  1 - cos(half-angle), in (0, 2] (2: every direction)
// 1 - cos(theta) = xi.x * one_minus_cos is uniform in solid angle; sin(theta) from it as
// sqrt(u (2 - u)), which keeps its digits for the narrow cones of small, far objects.
#ifndef SREFL_CONE_DIRECTION
#define SREFL_CONE_DIRECTION
#include "lib/constants.glsl"
vec3 srefl_cone_direction(vec2 xi, vec3 axis, vec3 e1, vec3 e2, float one_minus_cos) {
    float u = xi.x * one_minus_cos;
    float sin_t = sqrt(max(u * (2.0 - u), 0.0));
    float phi = SREFL_TWO_PI * xi.y;
    return (1.0 - u) * axis + sin_t * (cos(phi) * e1 + sin(phi) * e2);
}
#endif
