// The camera view's shadows of the direct light by mirror spheres: the product over the spheres of
// the light's visibility from F (docs/physics.md "Occlusion"). The block is floor/spheres.glsl's.
// Host inputs:
//   SREFL_HOST_SPHERE_COUNT                 spheres drawn, >= 1
//   SREFL_HOST_SPHERE_SHADOW(F, L, light, k)  sphere k's visibility in [0, 1]: the segment test
//                                           F -> L, or the soft-shadow closed form of a light with a size

float srefl_view_spheres_visibility(vec3 F, vec3 L, int light) {
    float visible = 1.0;
    for (int k = 0; k < SREFL_HOST_SPHERE_COUNT; ++k) visible *= SREFL_HOST_SPHERE_SHADOW(F, L, light, k);
    return visible;
}
