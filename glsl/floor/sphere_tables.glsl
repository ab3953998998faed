// The project's floor shader, part for tabulated mirror spheres (docs/physics.md, "The sphere in
// one fetch"): E of light x sphere pair p read from layer p of a float texture array filled by the
// exact solver (floor/sphere_table_fill.frag.glsl, host/gl/sphere_tables.*) whenever the light or
// the sphere moves, with one bilinear fetch a fragment instead of the solve. Compiled in only when
// the host asks for tables. Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_SPHERE_COUNT              spheres drawn, >= 1
//   SREFL_HOST_SAMPLER_2D_ARRAY(u)       the target's declaration of a highp 2-D array sampler on unit u
//   SREFL_HOST_UNIT_SPHERE_TABLES        srefl_sphere_tables' texture unit (Vulkan: its binding)
#include "lib/sphere_table_warp.glsl"
#include "floor/sphere_blocks.glsl"

// Layer p: E w at uv (lib/sphere_table_warp.glsl), GL_LINEAR, clamped to the edge (past the
// outermost texel centers, |d| > c (n - 1), E w is near its limit, constant).
SREFL_HOST_SAMPLER_2D_ARRAY(SREFL_HOST_UNIT_SPHERE_TABLES) srefl_sphere_tables;

// E [W/m^2] of sphere k under light `light` at floor point F (relative to the origin).
float srefl_floor_sphere_table(vec3 F, int light, int k) {
    int p = light * SREFL_HOST_SPHERE_COUNT + k;
    vec4 pair = srefl_sphere_cutoff[p];
    vec2 e = (F.xz - pair.xy) * pair.w;
    return texture(srefl_sphere_tables, vec3(srefl_sphere_table_uv(e), float(p))).r * srefl_sphere_table_weight_inverse(e);
}
