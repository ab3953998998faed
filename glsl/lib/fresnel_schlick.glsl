// srefl_fresnel_schlick: Schlick's approximation of Fresnel's reflectance (docs/physics.md "Fresnel").
//   r0  the reflectance at normal incidence, in [0, 1]
//   c   cos(theta), theta the angle of incidence (clamped to [0, 1])
// Returns r0 + (1 - r0)(1 - c)^5. Twin: ref::fresnel_schlick (reference/fresnel.hpp); float32
// against it: 2.0e-7 absolute at most over c in [0, 1], r0 in [0, 1] (measured by
// FresnelTwins_GL.SchlickMatchesItsTwin, which holds 5e-7).
// Error: float32 <= 2.6e-7 abs (2e4 random r0 and cosines in [0, 1]); model 0 (exact);
//   measured by HeaderErrors_GL.fresnel_schlick
#ifndef SREFL_FRESNEL_SCHLICK
#define SREFL_FRESNEL_SCHLICK
float srefl_fresnel_schlick(float r0, float c) {
    float m = 1.0 - clamp(c, 0.0, 1.0);
    float m2 = m * m;
    return r0 + (1.0 - r0) * (m2 * m2 * m);
}
#endif
