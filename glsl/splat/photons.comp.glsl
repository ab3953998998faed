// The brute force's photon pass (`--method splat`, docs/physics.md "Brute force"): photon k of one
// light x object pair leaves the light in a direction d uniform over the cone that subtends the
// object, is reflected by the law of reflection, and counts 1 in the floor pixel it lands in
// (splat/photon_pair.glsl); the host turns counts into irradiance with one weight per pair
// (resolve.comp.glsl). GL 4.5 core has no float atomics, and additive blending of GL_POINTS into
// R32F rounds once per photon: at 2^24 photons in a pixel it stops adding at all.
// Where the photon leaves from is the host's (SREFL_HOST_PHOTON_ORIGIN(h, d), h the photon's hash):
// a point light's center, or, for a light that is a ball, a point of its surface drawn from two
// more uniforms (the hash of the hash) by a file only such a pass includes (host/gl/splat_pass.cpp,
// which says why every photon still carries the same power); a scene of point lights compiles none
// of it.
// Host-written prologue: #version 430 core, SREFL_SPLAT_LOCAL_SIZE, SREFL_HOST_PHOTON_ORIGIN and the
// bindings SREFL_HOST_BINDING_SPLAT_PAIR, SREFL_HOST_BINDING_SPLAT_COUNTS (host/shader_interface.hpp).
#include "splat/pcg3d.glsl"
#include "splat/cone_direction.glsl"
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
        srefl_photon_bin(SREFL_HOST_PHOTON_ORIGIN(h, d), d);
    }
}
