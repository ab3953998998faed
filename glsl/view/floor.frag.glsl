// The camera view's floor, per fragment: a Lambertian floor's radiance albedo/pi * E, with E the
// direct irradiance of every light (I cos(theta)/d^2, docs/physics.md "Setting") plus the reflected
// irradiance of the same composed functions the floor map evaluates (srefl_floor_reflected), at
// SREFL_HOST_VIEW_SAMPLES points of the pixel's image on the floor (1: its center), each
// through SREFL_HOST_FLOOR_REFLECTED with its share of that image. Where the host defines
// SREFL_HOST_DIRECT_VISIBILITY(F, L, light), each light's direct term is multiplied by it: the
// fraction of the light that the objects leave visible from F (its shadows; glsl/view/shadow_*.glsl).
// Exposed, tone-mapped, sRGB-encoded; linear radiance where srefl_view_shading.w > 0.
// Host inputs: those of glsl/floor/reflected.glsl, SREFL_HOST_IN(location),
//   SREFL_HOST_VIEW_SAMPLES                shading samples per pixel, >= 1
//   SREFL_HOST_FLOOR_REFLECTED(F, Fx, Fy, g)  E of the sample centered on F whose floor steps
//                                          along the screen's x and y are Fx, Fy, g the relative
//                                          change of 1/depth per step (srefl_floor_reflected(F), or
//                                          the variant whose edges are blurred over that area)
//   SREFL_HOST_DIRECT_VISIBILITY(F, L, light)  optional: the light's visible fraction from F
#include "lib/point_irradiance.glsl"
#include "view/view_block.glsl"
#include "view/reinhard.glsl"
#include "view/srgb_encode.glsl"
#include "lib/constants.glsl"

SREFL_HOST_IN(0) vec3 srefl_view_position;
SREFL_HOST_OUT(0) vec4 srefl_frag_color;

void main() {
    vec3 F = vec3(srefl_view_position.x, 0.0, srefl_view_position.z);
    // The pixel's image on the floor, taken here in uniform control flow (derivatives are
    // undefined inside the terms' branches). The screen maps to the floor by a homography: q, the
    // reciprocal of the clip w (1/depth), and F q are affine in window coordinates, so their
    // differences between neighbouring pixels are exact, where dFdx(F) is a chord of a curve (the
    // step grows by ~10 % a pixel at 3 degrees above the floor). Fx, Fy: dF/ds at the center;
    // g: the relative change of q per pixel.
    float q = gl_FragCoord.w;
    float qx = dFdx(q);
    float qy = dFdy(q);
    vec3 Fx = (dFdx(F * q) - F * qx) / q;
    vec3 Fy = (dFdy(F * q) - F * qy) / q;
    vec2 g = vec2(qx, qy) / q;
    float E = 0.0;
    // Samples at pixel offsets s, (i + 1/2)/n across x and the golden-ratio sequence across y:
    // stratified for any n; each takes a 1/sqrt(n) share of the pixel's sides, placed by the
    // homography F(s) = F + (s.x Fx + s.y Fy)/D, D = 1 + s.g, with its steps and g there.
    float share = inversesqrt(float(SREFL_HOST_VIEW_SAMPLES));
    // One sample: its trip written out, no loop (glsl/floor/reflected.glsl says why).
#if SREFL_HOST_VIEW_SAMPLES == 1
    {
        const int i = 0;
#else
    for (int i = 0; i < SREFL_HOST_VIEW_SAMPLES; ++i) {
#endif
        vec2 s = vec2((float(i) + 0.5) / float(SREFL_HOST_VIEW_SAMPLES) - 0.5, fract(float(i) * 0.6180339887 + 0.5) - 0.5);
        float D = 1.0 + dot(s, g);
        vec3 d = (s.x * Fx + s.y * Fy) / D;
        E += SREFL_HOST_FLOOR_REFLECTED(F + d, share * (Fx - d * g.x) / D, share * (Fy - d * g.y) / D, share * g / D);
    }
    E /= float(SREFL_HOST_VIEW_SAMPLES);
    if (srefl_view_shading.z > 0.0) {
        for (int k = 0; k < SREFL_HOST_LIGHT_COUNT; ++k) {
#ifdef SREFL_HOST_DIRECT_VISIBILITY
            E += srefl_point_irradiance(F, srefl_light[k].xyz, srefl_light[k].w) *
                 SREFL_HOST_DIRECT_VISIBILITY(F, srefl_light[k].xyz, k);
#else
            E += srefl_point_irradiance(F, srefl_light[k].xyz, srefl_light[k].w);
#endif
        }
    }
    float radiance = srefl_view_shading.x * SREFL_INV_PI * E;  // albedo/pi * E
    srefl_frag_color = srefl_view_shading.w > 0.0
                           ? vec4(vec3(radiance), 1.0)
                           : vec4(srefl_srgb_encode(srefl_reinhard(vec3(radiance * srefl_view_shading.y))), 1.0);
}
