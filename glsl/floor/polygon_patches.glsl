// The floor shader's polygons by the paper's method (--method paper): the host computes every
// light x polygon pair's characteristic points once, in double (ref::polygon_patch_paper: the
// vertices' floor images from the virtual light), into SreflPolygonPairs; per fragment the test is
// then a point in a convex polygon on the floor (srefl_polygon_irradiance_patch). Where the patch
// is unbounded (a vertex at or above L') the host writes count 0 and the exact test takes over.
// Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_LIGHT_COUNT, SREFL_HOST_POLYGON_COUNT   lights and polygons, >= 1
//   SREFL_HOST_BINDING_POLYGON_PAIRS   SreflPolygonPairs' binding (host/shader_interface.hpp)

SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_POLYGON_PAIRS) SreflPolygonPairs {
    // pair p = light x SREFL_HOST_POLYGON_COUNT + polygon: corner i at 16 p + i (xz: the floor image)
    vec4 srefl_polygon_corner[16 * SREFL_HOST_LIGHT_COUNT * SREFL_HOST_POLYGON_COUNT];
    // [2 p]: (L', R I); [2 p + 1]: (corner count, 0: unbounded, 0, 0)
    vec4 srefl_polygon_patch[2 * SREFL_HOST_LIGHT_COUNT * SREFL_HOST_POLYGON_COUNT];
};

// E of polygon k at F for the light of index `light`, by the paper's method.
float srefl_floor_polygon_paper(vec3 F, vec3 L, float I, int light, int k) {
    int p = light * SREFL_HOST_POLYGON_COUNT + k;
    int count = int(srefl_polygon_patch[2 * p + 1].x);
    if (count == 0) return srefl_floor_polygon_exact(F, L, I, k);
    vec4 corners[16];
    for (int i = 0; i < 16; ++i) corners[i] = srefl_polygon_corner[16 * p + i];
    return srefl_polygon_irradiance_patch(F, corners, count, srefl_polygon_patch[2 * p].xyz, srefl_polygon_patch[2 * p].w);
}
