// The brute force's resolve pass: one pair's photon counts into the floor map,
// E += count * w with w = R I Omega / (N dx dz) [W/m^2 per photon] (the power each photon
// carries over the pixel's area), and the counts cleared for the next pair.
// Host-written prologue: #version 430 core, SREFL_SPLAT_LOCAL_SIZE and the bindings
// SREFL_HOST_BINDING_SPLAT_RESOLVE, SREFL_HOST_BINDING_SPLAT_COUNTS, SREFL_HOST_BINDING_SPLAT_MAP
// (host/shader_interface.hpp).
layout(local_size_x = SREFL_SPLAT_LOCAL_SIZE) in;

layout(std430, binding = SREFL_HOST_BINDING_SPLAT_COUNTS) buffer SreflSplatCounts {
    uint srefl_splat_count[];
};
layout(std430, binding = SREFL_HOST_BINDING_SPLAT_MAP) buffer SreflSplatMap {
    float srefl_splat_map[];
};

layout(std140, binding = SREFL_HOST_BINDING_SPLAT_RESOLVE) uniform SreflSplatResolve {
    float srefl_splat_weight;  // w
    uint srefl_splat_pixels;   // width * height
};

void main() {
    uint stride = gl_NumWorkGroups.x * uint(SREFL_SPLAT_LOCAL_SIZE);
    for (uint p = gl_GlobalInvocationID.x; p < srefl_splat_pixels; p += stride) {
        uint c = srefl_splat_count[p];
        if (c != 0u) {
            srefl_splat_map[p] += float(c) * srefl_splat_weight;
            srefl_splat_count[p] = 0u;
        }
    }
}
