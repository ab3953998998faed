// The camera view's shadows of the direct light by mirror polygons: the product over the polygons
// of the light's visibility from F (docs/physics.md "Occlusion"). The block is floor/polygons.glsl's.
// Host inputs:
//   SREFL_HOST_POLYGON_COUNT                     polygons drawn, >= 1
//   SREFL_HOST_POLYGON_SHADOW(F, L, light, V, k)  polygon k's (vertices V) visibility in [0, 1]: the
//                                                segment test F -> L, or the soft-shadow closed form

float srefl_view_polygons_visibility(vec3 F, vec3 L, int light) {
    float visible = 1.0;
    for (int k = 0; k < SREFL_HOST_POLYGON_COUNT; ++k) {
        vec4 V[16];
        for (int i = 0; i < 16; ++i) V[i] = srefl_polygon_vertex[16 * k + i];
        visible *= SREFL_HOST_POLYGON_SHADOW(F, L, light, V, k);
    }
    return visible;
}
