// The brute force's photon pass (`--method splat`, docs/physics.md "Brute force"): photon k of one
// light x object pair leaves the light in a direction uniform over the cone that subtends the
// object, is reflected by the law of reflection, and counts 1 in the floor pixel it lands in.
// Counting in integers (atomicAdd on a uint SSBO) is exact and independent of the order the GPU
// runs photons in; the host turns counts into irradiance with one weight per pair
// (resolve.comp.glsl). GL 4.5 core has no float atomics, and additive blending of GL_POINTS into
// R32F rounds once per photon: at 2^24 photons in a pixel it stops adding at all.
// Host-written prologue: #version 430 core, SREFL_SPLAT_LOCAL_SIZE and the bindings
// SREFL_HOST_BINDING_SPLAT_PAIR, SREFL_HOST_BINDING_SPLAT_COUNTS (host/shader_interface.hpp).
#include "splat/pcg3d.glsl"
#include "splat/cone_direction.glsl"
#include "splat/photon_floor_sphere.glsl"
#include "splat/photon_floor_disc.glsl"

layout(local_size_x = SREFL_SPLAT_LOCAL_SIZE) in;

layout(std140, binding = SREFL_HOST_BINDING_SPLAT_PAIR) uniform SreflSplatPair {
    vec4 srefl_splat_light;   // xyz: L relative to the map's origin
    vec4 srefl_splat_object;  // xyz: center, w: radius
    vec4 srefl_splat_normal;  // xyz: the disc's unit normal, w: 1 sphere, 0 disc
    vec4 srefl_splat_axis;    // xyz: the cone's axis, w: 1 - cos(half-angle)
    vec4 srefl_splat_e1;      // xyz: perpendicular to the axis
    vec4 srefl_splat_e2;      // xyz: perpendicular to both
    vec4 srefl_splat_grid;    // x0, z0 relative to the origin; 1/dx, 1/dz
    uvec4 srefl_splat_info;   // photons N, pair index, seed, map width
    uvec4 srefl_splat_info2;  // map height
};

layout(std430, binding = SREFL_HOST_BINDING_SPLAT_COUNTS) buffer SreflSplatCounts {
    uint srefl_splat_count[];
};

void main() {
    uint n = srefl_splat_info.x;
    uint stride = gl_NumWorkGroups.x * uint(SREFL_SPLAT_LOCAL_SIZE);
    int width = int(srefl_splat_info.w), height = int(srefl_splat_info2.x);
    for (uint k = gl_GlobalInvocationID.x; k < n; k += stride) {
        uvec3 h = srefl_pcg3d(uvec3(k, srefl_splat_info.y, srefl_splat_info.z));
        vec2 xi = vec2(h.xy >> 8u) * (1.0 / 16777216.0);  // 24 bits: uniform in [0, 1)
        vec3 d = srefl_cone_direction(xi, srefl_splat_axis.xyz, srefl_splat_e1.xyz, srefl_splat_e2.xyz,
                                      srefl_splat_axis.w);
        vec3 L = srefl_splat_light.xyz, C = srefl_splat_object.xyz;
        float r = srefl_splat_object.w;
        vec3 hit = srefl_splat_normal.w > 0.5 ? srefl_photon_floor_sphere(L, d, C, r)
                                              : srefl_photon_floor_disc(L, d, C, srefl_splat_normal.xyz, r);
        vec2 f = floor((hit.xy - srefl_splat_grid.xy) * srefl_splat_grid.zw);
        if (hit.z > 0.0 && f.x >= 0.0 && f.y >= 0.0 && f.x < float(width) && f.y < float(height)) {
            atomicAdd(srefl_splat_count[int(f.y) * width + int(f.x)], 1u);
        }
    }
}
