// The camera view's rays (docs/physics.md "The camera's view"): one full-screen draw after the
// floor. Per fragment the camera ray through the pixel's center meets, nearest first, the floor
// y = 0, a light sphere, a mirror, or nothing. The floor the ray meets first inside the floor quad
// is the floor pass's (discarded here); everything else is shaded here: a light sphere its
// radiance; a mirror the reflected ray's radiance times its reflectance and Fresnel's factor, at most
// SREFL_TRACE_MAX_REFLECTIONS in all, then the environment; the floor seen in a mirror (or beyond
// the quad) albedo/pi * (the lights' direct irradiance with the objects' shadows + the reflected
// irradiance of the same composed functions the floor pass evaluates, srefl_floor_reflected); the
// floor from below and the faces that are not mirrors black; nothing: the environment. Linear
// radiance where srefl_view_shading.w > 0 (the float target of `render -o OUT.pfm`), else
// exposed, tone-mapped and sRGB-encoded as the floor's.
// Host inputs: those of glsl/floor/reflected.glsl, SREFL_HOST_OUT(location),
//   SREFL_HOST_TRACE_OBJECTS(o, d, skip, t0, h)  the kinds' srefl_trace_<kind>(o, d, skip, t0, h)
//                                             calls (view/trace_*.glsl), then the lights' where
//                                             some light has a radius
//   SREFL_HOST_DIRECT_VISIBILITY(F, L, light)  the light's visible fraction from F (1.0: no object)
//   SREFL_HOST_TRACE_FRESNEL(id, c)            the mirror id's Fresnel factor at c = cos(theta)
//                                             (view/trace_fresnel.glsl; 1.0: no object has Fresnel)
#include "lib/point_irradiance.glsl"
#include "view/view_block.glsl"
#include "view/trace_block.glsl"
#include "view/trace_hit.glsl"
#include "view/reinhard.glsl"
#include "view/srgb_encode.glsl"
#include "lib/constants.glsl"

#define SREFL_TRACE_MAX_REFLECTIONS 2

SREFL_HOST_OUT(0) vec4 srefl_frag_color;

SreflTraceHit srefl_trace_nearest(vec3 o, vec3 d, int skip, float t0) {
    SreflTraceHit h = SreflTraceHit(3e38, vec3(0.0), SREFL_TRACE_NOTHING, -1, 0.0);
    if (d.y != 0.0) {
        float t = -o.y / d.y;
        if (t > t0) h = SreflTraceHit(t, vec3(0.0, 1.0, 0.0), SREFL_TRACE_FLOOR, -1, 0.0);
    }
    SREFL_HOST_TRACE_OBJECTS(o, d, skip, t0, h);
    return h;
}

// The floor's radiance at F (y = 0) seen from above.
float srefl_trace_floor_radiance(vec3 F) {
    float E = srefl_floor_reflected(F);
    for (int k = 0; k < SREFL_HOST_LIGHT_COUNT; ++k)
        E += srefl_point_irradiance(F, srefl_light[k].xyz, srefl_light[k].w) *
             SREFL_HOST_DIRECT_VISIBILITY(F, srefl_light[k].xyz, k);
    return srefl_view_shading.x * SREFL_INV_PI * E;
}

void main() {
    // GL's window y runs up: NDC (x, y) of the pixel's center.
    vec2 s = 2.0 * gl_FragCoord.xy / vec2(srefl_trace_right.w, srefl_trace_up.w) - 1.0;
    vec3 d = normalize(srefl_trace_forward.xyz + s.x * srefl_trace_right.xyz + s.y * srefl_trace_up.xyz);
    vec3 o = srefl_trace_eye.xyz;
    vec3 throughput = vec3(1.0);
    vec3 radiance = vec3(0.0);
    int skip = -1;
    for (int reflections = 0; reflections <= SREFL_TRACE_MAX_REFLECTIONS; ++reflections) {
        SreflTraceHit h = srefl_trace_nearest(o, d, skip, reflections == 0 ? 0.0 : srefl_trace_eye.w);
        if (h.kind == SREFL_TRACE_NOTHING) {
            radiance = throughput * srefl_trace_environment.rgb;
            break;
        }
        if (h.kind == SREFL_TRACE_DARK) break;
        if (h.kind == SREFL_TRACE_LIGHT) {
            radiance = throughput * h.value;
            break;
        }
        if (h.kind == SREFL_TRACE_FLOOR) {
            if (!(o.y > 0.0)) break;  // the floor from below is not lit
            vec3 F = vec3(o.x + h.t * d.x, 0.0, o.z + h.t * d.z);
            if (reflections == 0) {
                // The floor pass drew it where its quad reaches and the far plane does not clip it.
                vec4 c = srefl_view_clip * vec4(F, 1.0);
                bool quad = F.x >= srefl_view_floor.x && F.x <= srefl_view_floor.z && F.z >= srefl_view_floor.y &&
                            F.z <= srefl_view_floor.w;
                if (quad && c.z <= c.w) discard;
            }
            radiance = throughput * srefl_trace_floor_radiance(F);
            break;
        }
        // A mirror: the reflected ray, or at a third mirror the environment.
        if (reflections == SREFL_TRACE_MAX_REFLECTIONS) {
            radiance = throughput * srefl_trace_environment.rgb;
            break;
        }
        throughput *= h.value * SREFL_HOST_TRACE_FRESNEL(h.id, abs(dot(d, h.n)));
        o += h.t * d;
        d = normalize(reflect(d, h.n));
        skip = h.id;
    }
    srefl_frag_color = srefl_view_shading.w > 0.0
                           ? vec4(radiance, 1.0)
                           : vec4(srefl_srgb_encode(srefl_reinhard(radiance * srefl_view_shading.y)), 1.0);
}
