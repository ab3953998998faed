// The camera view's rays against the light spheres: a light of radius rho > 0 shows its radiance
// Le = I/(pi rho^2); a point light has no image. The block is floor/light_sizes.glsl's.
#include "lib/constants.glsl"
void srefl_trace_lights(vec3 o, vec3 d, float t0, inout SreflTraceHit h) {
    for (int k = 0; k < SREFL_HOST_LIGHT_COUNT; ++k) {
        float rho = srefl_light_size[k].x;
        if (!(rho > 0.0)) continue;
        vec2 t = srefl_trace_sphere_roots(o, d, srefl_light[k].xyz, rho);
        float at = t.x > t0 ? t.x : t.y;
        if (!(at > t0)) continue;
        srefl_trace_keep(h, at, vec3(0.0), SREFL_TRACE_LIGHT, k, srefl_light[k].w / (SREFL_PI * rho * rho));
    }
}
