// The floor shader's sum over the mirror polygons (after glsl/floor/polygons.glsl and, under the
// paper's method, glsl/floor/polygon_patches.glsl).
// Host inputs:
//   SREFL_HOST_POLYGON_COUNT                   polygons drawn, >= 1
//   SREFL_HOST_POLYGON_TERM(F, L, I, light, k)  srefl_floor_polygon_paper or srefl_floor_polygon_exact
//   SREFL_HOST_POLYGON_UNBLOCKED(F, L, light, k, e)  the term e of polygon k as it reaches F: e
//                                              itself, or 0 where another object stands in its path

// (E, how many polygons light F, which: floor/floor_term.glsl): they let the map pass see one patch's edge inside another.
#include "floor/floor_term.glsl"
vec3 srefl_floor_polygons(vec3 F, vec3 L, float I, int light) {
    vec3 E = vec3(0.0);
#if SREFL_HOST_POLYGON_COUNT == 1
    {  // one trip written out (floor/reflected.glsl says why)
        const int k = 0;
#else
    for (int k = 0; k < SREFL_HOST_POLYGON_COUNT; ++k) {
#endif
        float e = SREFL_HOST_POLYGON_TERM(F, L, I, light, k);
        e = SREFL_HOST_POLYGON_UNBLOCKED(F, L, light, k, e);
        E += srefl_floor_term(e, light, 1024 + k);
    }
    return E;
}
