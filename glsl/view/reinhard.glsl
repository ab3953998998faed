// srefl_reinhard: the Reinhard tone curve x/(1 + x), per channel.
//   x  exposed linear radiance, >= 0
// Returns display-linear values in [0, 1): 1 is never reached, so highlights keep a gradient.
#ifndef SREFL_GUARD_REINHARD
#define SREFL_GUARD_REINHARD
vec3 srefl_reinhard(vec3 x) {
    return x / (1.0 + x);
}
#endif
