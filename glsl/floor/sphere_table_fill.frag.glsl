// Fills one layer of the tabulated spheres' texture array (floor/sphere_tables.glsl): texel
// (i, j) of pair p = light x SREFL_HOST_SPHERE_COUNT + sphere holds E w at the floor point of
// uv = ((i, j) + 1/2)/n, E by the exact solver (SREFL_HOST_SPHERE_TABLE_TERM, whose file the host
// puts first), w and the warp of lib/sphere_table_warp.glsl. Drawn by the host
// (host/gl/sphere_tables.*) over an n x n viewport, one draw a layer.
// Host inputs:
//   SREFL_HOST_LIGHT_COUNT, SREFL_HOST_SPHERE_COUNT and the blocks' bindings (floor/reflected.glsl,
//                                floor/sphere_blocks.glsl, which the host puts first)
//   SREFL_HOST_SPHERE_TABLE_SIZE the table's side n [texels]
//   SREFL_HOST_SPHERE_TABLE_TERM(F, light, k)  E of sphere k under light `light` at the floor point
//                                F: srefl_sphere_irradiance_exact, or its form for lights with a size
//   srefl_sphere_table_pair      the layer's pair p (a plain uniform: the fill is the host's pass)
#include "lib/sphere_table_warp.glsl"
#include "floor/sphere_blocks.glsl"

uniform int srefl_sphere_table_pair;

layout(location = 0) out vec4 srefl_frag_table;

void main() {
    int p = srefl_sphere_table_pair;
    int light = p / SREFL_HOST_SPHERE_COUNT, k = p - light * SREFL_HOST_SPHERE_COUNT;
    vec4 pair = srefl_sphere_cutoff[p];
    vec2 uv = gl_FragCoord.xy / float(SREFL_HOST_SPHERE_TABLE_SIZE);
    vec2 e = srefl_sphere_table_offset(uv);
    vec3 F = vec3(pair.xy + e / pair.w, 0.0).xzy;
    float E = SREFL_HOST_SPHERE_TABLE_TERM(F, light, k);
    srefl_frag_table = vec4(E / srefl_sphere_table_weight_inverse(e), 0.0, 0.0, 1.0);
}
