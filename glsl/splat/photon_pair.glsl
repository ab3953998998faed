// The photon pass's pair part (splat/photons.comp.glsl, for point lights and lights with a size
// alike): one light x object pair's block, the counts buffer, and srefl_photon_bin, which follows one
// photon from its origin on the light to the floor and counts it in its pixel. Counting in
// integers (atomicAdd on a uint SSBO) is exact and independent of the order the GPU runs photons
// in; every photon of a pair carries the same power, the one weight of the resolve pass.
// Host-written prologue: the bindings SREFL_HOST_BINDING_SPLAT_PAIR, SREFL_HOST_BINDING_SPLAT_COUNTS
// (host/shader_interface.hpp).
#include "splat/photon_floor_sphere.glsl"
#include "splat/photon_floor_disc.glsl"
#ifndef SREFL_PHOTON_PAIR
#define SREFL_PHOTON_PAIR

layout(std140, binding = SREFL_HOST_BINDING_SPLAT_PAIR) uniform SreflSplatPair {
    vec4 srefl_splat_light;   // xyz: L relative to the map's origin, w: the light's radius (0 for a point)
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

// The photon from `origin` in unit direction d: reflected once by the pair's object and counted
// in the floor pixel it lands in, if it lands in the map.
void srefl_photon_bin(vec3 origin, vec3 d) {
    vec3 C = srefl_splat_object.xyz;
    float r = srefl_splat_object.w;
    vec3 hit = srefl_splat_normal.w > 0.5 ? srefl_photon_floor_sphere(origin, d, C, r)
                                          : srefl_photon_floor_disc(origin, d, C, srefl_splat_normal.xyz, r);
    vec2 f = floor((hit.xy - srefl_splat_grid.xy) * srefl_splat_grid.zw);
    int width = int(srefl_splat_info.w), height = int(srefl_splat_info2.x);
    if (hit.z > 0.0 && f.x >= 0.0 && f.y >= 0.0 && f.x < float(width) && f.y < float(height)) {
        atomicAdd(srefl_splat_count[int(f.y) * width + int(f.x)], 1u);
    }
}
#endif
