// srefl_srgb_encode: the sRGB transfer function (IEC 61966-2-1), per channel.
//   c  display-linear values, clamped to [0, 1]
// Returns the encoded values for an 8-bit, non-sRGB framebuffer. pow() is exp2/log2 inside, its
// error far below the 8-bit step.
#ifndef SREFL_GUARD_SRGB_ENCODE
#define SREFL_GUARD_SRGB_ENCODE
vec3 srefl_srgb_encode(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    vec3 lo = 12.92 * c;
    vec3 hi = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
    return mix(hi, lo, vec3(lessThanEqual(c, vec3(0.0031308))));
}
#endif
