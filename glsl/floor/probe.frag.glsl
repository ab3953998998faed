// The probe pass (`srefl probe`): each fragment is one receiver, a point F with unit normal N on
// any surface, and holds E there [W/m^2]: every light's reflection off every object, front side
// only, 0 inside an object (docs/physics.md, "Any receiver"). One evaluation a receiver, no
// sub-sampling. Receiver i sits at framebuffer pixel (i mod W, i div W); its F (relative to the
// pass's origin, which has y = 0 as the map pass's) is texel (2 x, y) of srefl_probe_receivers
// and its N texel (2 x + 1, y), both RGBA32F; N's w is 2, the trip count of the loop budget's
// witness. Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_LIGHT_COUNT                lights, >= 1 (SreflLights: floor/reflected.glsl)
//   SREFL_HOST_PROBE_TERMS(F, N, L, I, light)  the per-kind receiver sums compiled in (light: its index)
//   SREFL_HOST_PROBE_INSIDE(F)            true where F is inside a solid object (false without any)
//   SREFL_HOST_SAMPLER_2D(u)              the target's declaration of a highp 2-D sampler on unit u
//   SREFL_HOST_UNIT_PROBE_RECEIVERS       srefl_probe_receivers' texture unit

SREFL_HOST_SAMPLER_2D(SREFL_HOST_UNIT_PROBE_RECEIVERS) srefl_probe_receivers;

layout(location = 0) out vec4 srefl_frag_irradiance;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec3 F = texelFetch(srefl_probe_receivers, ivec2(2 * p.x, p.y), 0).xyz;
    vec4 Nw = texelFetch(srefl_probe_receivers, ivec2(2 * p.x + 1, p.y), 0);
    vec3 N = Nw.xyz;
    float E = 0.0;
    if (!SREFL_HOST_PROBE_INSIDE(F)) {
        for (int k = 0; k < SREFL_HOST_LIGHT_COUNT; ++k)
            E += SREFL_HOST_PROBE_TERMS(F, N, srefl_light[k].xyz, srefl_light[k].w, k);
    }
    // A driver that caps a fragment's loops (llvmpipe: 65535 passes in all) ends every loop once
    // the terms have spent the cap: this loop of Nw.w = 2 trips then runs once, and the receiver
    // reads -1 (E >= 0 otherwise), which the host refuses (host/gl/loop_budget.hpp).
    int passes = 0;
    for (int i = 0; i < int(Nw.w); ++i) ++passes;
    srefl_frag_irradiance = vec4(passes == int(Nw.w) ? E : -1.0, 0.0, 0.0, 1.0);
}
