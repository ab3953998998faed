// The probe pass's part for mirror spheres: their sum at a receiver (F, N) of any orientation,
// and whether F is inside one (docs/physics.md, "Any receiver"). The blocks are
// floor/sphere_blocks.glsl's, which the host puts before this file; no cutoff (one evaluation a
// receiver). Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_SPHERE_COUNT                          spheres drawn, >= 1
//   SREFL_HOST_PROBE_SPHERE_TERM(F, N, L, I, light, k)  E of sphere k for the light of index `light`:
//                                                    the method's receiver form (exact: the point formula at
//                                                    the light's center whatever its size; paper: the
//                                                    tangency model, with the light's size where one has
//                                                    one), whose file the host puts before this one
//   SREFL_HOST_SPHERE_UNBLOCKED                      as floor/spheres.glsl

// light: the light's index (the term's, for the size and SREFL_HOST_SPHERE_UNBLOCKED).
float srefl_probe_spheres(vec3 F, vec3 N, vec3 L, float I, int light) {
    float E = 0.0;
    for (int k = 0; k < SREFL_HOST_SPHERE_COUNT; ++k) {
        float e = SREFL_HOST_PROBE_SPHERE_TERM(F, N, L, I, light, k);
        E += SREFL_HOST_SPHERE_UNBLOCKED(F, L, light, k, e);
    }
    return E;
}

// F strictly inside a sphere: its receivers get 0 (contract, "Light on any surface").
bool srefl_probe_inside_spheres(vec3 F) {
    for (int k = 0; k < SREFL_HOST_SPHERE_COUNT; ++k) {
        vec3 w = F - srefl_sphere_center[k].xyz;
        if (dot(w, w) < srefl_sphere_center[k].w * srefl_sphere_center[k].w) return true;
    }
    return false;
}
