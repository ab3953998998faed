// The floor map pass (`srefl floor`): each fragment is one pixel of the floor seen straight from
// above, and holds the mean of E over its area (contract). Sub-sampling as the CPU reference
// (host/reference/floor_map.hpp): the trapezoidal mean over an (SREFL_HOST_BASE_SUBSAMPLES + 1)^2
// lattice that reaches the pixel's border; where it sees both lit and unlit points the pixel
// holds an edge and the mean of an SREFL_HOST_EDGE_SUBSAMPLES^2 midpoint grid replaces it. "Lit"
// counts the nonzero light x object terms, so one patch's edge inside another object's light
// (which may cover the whole floor) is an edge too: the count's min and max over it differ; so is
// one term's edge meeting another's, where the count stays and which terms are lit changes.
// SREFL_HOST_BASE_SUBSAMPLES = 1 is the real-time pass: one evaluation at the pixel's center,
// through SREFL_HOST_FLOOR_REFLECTED with the grid cell as the pixel's extent on the floor.
// Framebuffer row y is the map's row j = y, covering z in [z0 + y dz, z0 + (y + 1) dz].
// Host inputs:
//   SREFL_HOST_BASE_SUBSAMPLES    lattice intervals per pixel side; 1: the real-time pass
//   SREFL_HOST_EDGE_SUBSAMPLES    the edge pixels' midpoint grid side
//   SREFL_HOST_FLOOR_REFLECTED(F, Fx, Fy, g)  E of the pixel centered on F whose floor steps along
//                                 the screen's x and y are Fx, Fy, g the relative change of
//                                 1/depth per step, 0 here (srefl_floor_reflected(F), or the
//                                 variant whose edges are blurred over that area)
//   SREFL_HOST_BINDING_GRID       SreflGrid's binding (host/shader_interface.hpp, floor/map_grid.glsl)
// On a driver that caps a fragment's loop iterations (llvmpipe), the host draws the same sums in
// runs instead (floor/map_chunk.frag.glsl).

#include "floor/map_grid.glsl"

layout(location = 0) out vec4 srefl_frag_irradiance;

// The midpoint mean of E over a k x k grid of the pixel.
float srefl_grid_mean(vec2 pixel, int k) {
    float sum = 0.0;
    for (int b = 0; b < k; ++b) {
        for (int a = 0; a < k; ++a) {
            sum += srefl_floor_reflected(srefl_floor_point(pixel + (vec2(a, b) + 0.5) / float(k)));
        }
    }
    return sum / float(k * k);
}

// (trapezoidal mean of E, 1.0 where the lit terms' count or which they are varies) over the
// lattice u, v = a/k, b/k.
vec2 srefl_lattice_mean(vec2 pixel, int k) {
    float sum = 0.0;
    vec2 lit = vec2(1e30, -1e30), which = vec2(1e30, -1e30);
    for (int b = 0; b <= k; ++b) {
        for (int a = 0; a <= k; ++a) {
            vec3 E = srefl_floor_reflected_terms(srefl_floor_point(pixel + vec2(a, b) / float(k)));
            float w = (a == 0 || a == k ? 0.5 : 1.0) * (b == 0 || b == k ? 0.5 : 1.0);
            sum += w * E.x;
            lit = vec2(min(lit.x, E.y), max(lit.y, E.y));
            which = vec2(min(which.x, E.z), max(which.y, E.z));
        }
    }
    return vec2(sum / float(k * k), lit.x != lit.y || which.x != which.y ? 1.0 : 0.0);
}

void main() {
    vec2 pixel = floor(gl_FragCoord.xy);
#if SREFL_HOST_BASE_SUBSAMPLES == 1
    float E = SREFL_HOST_FLOOR_REFLECTED(srefl_floor_point(pixel + 0.5), vec3(srefl_grid.z, 0.0, 0.0),
                                         vec3(0.0, 0.0, srefl_grid.w), vec2(0.0));
#else
    vec2 m = srefl_lattice_mean(pixel, SREFL_HOST_BASE_SUBSAMPLES);
    float E = m.y > 0.0 ? srefl_grid_mean(pixel, SREFL_HOST_EDGE_SUBSAMPLES) : m.x;
#endif
    srefl_frag_irradiance = vec4(E, 0.0, 0.0, 1.0);
}
