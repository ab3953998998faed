// The brute force's photon pass for a light with a size (`--method splat`, docs/physics.md "Brute
// force", "Lights with a size"): a sphere of radius rho and radiance Le = I/(pi rho^2). Photon k
// of a pair takes a direction d uniform over the cone from the light's center that covers the
// object's (bounding) sphere grown by rho -- every ray from the light's surface that meets the
// object lies in it, since the ray from L parallel to it passes within r + rho of the center --
// and an origin x on the light's surface, cosine-distributed about d
// (srefl_sized_light_origin): its projection on the plane across d is uniform over the light's
// disc of area pi rho^2. The pair (x, d) has the density of the emitted power, Le cos(x, d) dA
// dOmega, so every photon carries the same power Le pi rho^2 Omega / N = I Omega / N (Omega the
// cone's solid angle), as a point light's photons, and the resolve pass's one weight per pair
// holds; the light's total power is 4 pi I (rho -> 0 is the point light). Same counting as
// photons.comp.glsl (splat/photon_pair.glsl). The host-side mirror: ref::trace_photons.
// Host-written prologue: #version 430 core, SREFL_SPLAT_LOCAL_SIZE and the bindings
// SREFL_HOST_BINDING_SPLAT_PAIR, SREFL_HOST_BINDING_SPLAT_COUNTS (host/shader_interface.hpp).
#include "splat/pcg3d.glsl"
#include "splat/cone_direction.glsl"
#include "splat/sized_light_origin.glsl"
#include "splat/photon_pair.glsl"

layout(local_size_x = SREFL_SPLAT_LOCAL_SIZE) in;

void main() {
    uint n = srefl_splat_info.x;
    uint stride = gl_NumWorkGroups.x * uint(SREFL_SPLAT_LOCAL_SIZE);
    for (uint k = gl_GlobalInvocationID.x; k < n; k += stride) {
        uvec3 h = srefl_pcg3d(uvec3(k, srefl_splat_info.y, srefl_splat_info.z));
        vec2 xi = vec2(h.xy >> 8u) * (1.0 / 16777216.0);  // 24 bits: uniform in [0, 1)
        vec3 d = srefl_cone_direction(xi, srefl_splat_axis.xyz, srefl_splat_e1.xyz, srefl_splat_e2.xyz,
                                      srefl_splat_axis.w);
        // Two more uniforms for the origin: the hash of the hash (independent of xi's bits).
        uvec3 h2 = srefl_pcg3d(h);
        vec2 xi2 = vec2(h2.xy >> 8u) * (1.0 / 16777216.0);
        srefl_photon_bin(srefl_sized_light_origin(xi2, srefl_splat_light.xyz, srefl_splat_light.w, d), d);
    }
}
