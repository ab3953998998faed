// The probe pass (`srefl probe`): each fragment is one receiver, a point F with unit normal N on
// any surface, and holds E there [W/m^2]: every light's reflection off every object, front side
// only, 0 inside an object (docs/physics.md, "Any receiver"). One evaluation a receiver, no
// sub-sampling. Receiver i sits at framebuffer pixel (i mod W, i div W); its F (relative to the
// pass's origin, which has y = 0 as the map pass's) is texel (2 x, y) of srefl_probe_receivers
// and its N texel (2 x + 1, y), both RGBA32F. Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_LIGHT_COUNT                lights, >= 1 (SreflLights: floor/reflected.glsl)
//   SREFL_HOST_PROBE_TERMS(F, N, L, I, light)  the per-kind receiver sums compiled in (light: its index)
//   SREFL_HOST_PROBE_INSIDE(F)            true where F is inside an object (false without spheres)
//   SREFL_HOST_SAMPLER_2D(u)              the target's declaration of a highp 2-D sampler on unit u
//   SREFL_HOST_UNIT_PROBE_RECEIVERS       srefl_probe_receivers' texture unit

SREFL_HOST_SAMPLER_2D(SREFL_HOST_UNIT_PROBE_RECEIVERS) srefl_probe_receivers;

layout(location = 0) out vec4 srefl_frag_irradiance;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec3 F = texelFetch(srefl_probe_receivers, ivec2(2 * p.x, p.y), 0).xyz;
    vec3 N = texelFetch(srefl_probe_receivers, ivec2(2 * p.x + 1, p.y), 0).xyz;
    float E = 0.0;
    if (!SREFL_HOST_PROBE_INSIDE(F)) {
        for (int k = 0; k < SREFL_HOST_LIGHT_COUNT; ++k)
            E += SREFL_HOST_PROBE_TERMS(F, N, srefl_light[k].xyz, srefl_light[k].w, k);
    }
    srefl_frag_irradiance = vec4(E, 0.0, 0.0, 1.0);
}
