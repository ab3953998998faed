// The floor map pass (`srefl floor`): each fragment is one pixel of the floor seen straight from
// above, and holds the mean of E over its area (contract). Sub-sampling as the CPU reference
// (host/reference/floor_map.hpp): the trapezoidal mean over an (SREFL_BASE_SUBSAMPLES + 1)^2
// lattice that reaches the pixel's border; where it sees both lit and unlit points the pixel
// holds an edge and the mean of an SREFL_EDGE_SUBSAMPLES^2 midpoint grid replaces it.
// SREFL_BASE_SUBSAMPLES = 1 is the real-time pass: one evaluation at the pixel's center.
// Framebuffer row y is the map's row j = y, covering z in [z0 + y dz, z0 + (y + 1) dz].

SREFL_UNIFORM_BLOCK(3) SreflGrid {
    vec4 srefl_grid;  // x0, z0 relative to the origin; dx, dz
};

layout(location = 0) out vec4 srefl_frag_irradiance;

vec2 srefl_grid_mean(vec2 pixel, int k) {
    float sum = 0.0;
    float lit = 0.0;
    for (int b = 0; b < k; ++b) {
        for (int a = 0; a < k; ++a) {
            vec2 uv = pixel + (vec2(a, b) + 0.5) / float(k);
            float E = srefl_floor_reflected(vec3(srefl_grid.x + uv.x * srefl_grid.z, 0.0,
                                                 srefl_grid.y + uv.y * srefl_grid.w));
            sum += E;
            lit += E > 0.0 ? 1.0 : 0.0;
        }
    }
    return vec2(sum / float(k * k), lit);
}

// (trapezoidal mean, lit count) over the lattice u, v = a/k, b/k, a, b = 0..k.
vec2 srefl_lattice_mean(vec2 pixel, int k) {
    float sum = 0.0;
    float lit = 0.0;
    for (int b = 0; b <= k; ++b) {
        for (int a = 0; a <= k; ++a) {
            vec2 uv = pixel + vec2(a, b) / float(k);
            float E = srefl_floor_reflected(vec3(srefl_grid.x + uv.x * srefl_grid.z, 0.0,
                                                 srefl_grid.y + uv.y * srefl_grid.w));
            float w = (a == 0 || a == k ? 0.5 : 1.0) * (b == 0 || b == k ? 0.5 : 1.0);
            sum += w * E;
            lit += E > 0.0 ? 1.0 : 0.0;
        }
    }
    return vec2(sum / float(k * k), lit);
}

void main() {
    vec2 pixel = floor(gl_FragCoord.xy);
#if SREFL_BASE_SUBSAMPLES == 1
    vec2 m = srefl_grid_mean(pixel, 1);
#else
    vec2 m = srefl_lattice_mean(pixel, SREFL_BASE_SUBSAMPLES);
    if (m.y > 0.0 && m.y < float((SREFL_BASE_SUBSAMPLES + 1) * (SREFL_BASE_SUBSAMPLES + 1))) {
        m = srefl_grid_mean(pixel, SREFL_EDGE_SUBSAMPLES);
    }
#endif
    srefl_frag_irradiance = vec4(m.x, 0.0, 0.0, 1.0);
}
