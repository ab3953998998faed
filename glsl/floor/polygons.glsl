// The project's floor shader, part for flat convex mirror polygons: their block and the exact,
// inverse test of one polygon (srefl_polygon_irradiance_exact). Compiled in only when the scene
// has polygons; positions are relative to the floor map's origin. Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_POLYGON_COUNT      polygons drawn, >= 1
//   SREFL_HOST_BINDING_POLYGONS   SreflPolygons' binding (host/shader_interface.hpp)

SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_POLYGONS) SreflPolygons {
    vec4 srefl_polygon_vertex[16 * SREFL_HOST_POLYGON_COUNT];  // polygon k's vertex i at 16 k + i; w unused
    vec4 srefl_polygon_plane[SREFL_HOST_POLYGON_COUNT];        // xyz: the centroid P, w: the vertex count
    vec4 srefl_polygon_normal[SREFL_HOST_POLYGON_COUNT];       // xyz: unit n, w: R
};

// E of polygon k at F by the exact inverse test.
float srefl_floor_polygon_exact(vec3 F, vec3 L, float I, int k) {
    vec4 V[16];
    for (int i = 0; i < 16; ++i) V[i] = srefl_polygon_vertex[16 * k + i];
    return srefl_polygon_irradiance_exact(F, L, I, srefl_polygon_plane[k].xyz, srefl_polygon_normal[k].xyz, V,
                                          int(srefl_polygon_plane[k].w), srefl_polygon_normal[k].w);
}
