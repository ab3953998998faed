// The map pass's grid (map.frag.glsl, map_chunk.frag.glsl, loop_census.frag.glsl): pixel (i, j)
// covers x in [x0 + i dx, x0 + (i + 1) dx], z in [z0 + j dz, z0 + (j + 1) dz].
// Host inputs:
//   SREFL_HOST_BINDING_GRID       SreflGrid's binding (host/shader_interface.hpp)

SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_GRID) SreflGrid {
    vec4 srefl_grid;  // x0, z0 relative to the origin; dx, dz
};

// The floor point at grid coordinates uv (pixel (i, j) spans uv in [i, i + 1] x [j, j + 1]).
vec3 srefl_floor_point(vec2 uv) {
    return vec3(srefl_grid.x + uv.x * srefl_grid.z, 0.0, srefl_grid.y + uv.y * srefl_grid.w);
}
