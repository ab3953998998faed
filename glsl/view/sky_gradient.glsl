// srefl_sky_gradient: the camera view's stand-in environment, display-linear.
//   d  a unit direction
// Returns a sky (pale at the horizon, deeper blue at the zenith) for d.y >= 0 and a grey ground
// darkening downwards for d.y < 0. Not physical: it only lets a mirror read as a mirror.
#ifndef SREFL_GUARD_SKY_GRADIENT
#define SREFL_GUARD_SKY_GRADIENT
vec3 srefl_sky_gradient(vec3 d) {
    float t = sqrt(abs(d.y));
    return d.y >= 0.0 ? mix(vec3(0.60, 0.66, 0.75), vec3(0.12, 0.24, 0.52), t)
                      : mix(vec3(0.30, 0.29, 0.27), vec3(0.05, 0.05, 0.05), t);
}
#endif
