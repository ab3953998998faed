// The project's floor shader, part for mirror spheres: their uniforms and their sum.
// Compiled in only when the scene has spheres; positions are relative to the floor map's origin.
// Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_LIGHT_COUNT        lights, >= 1
//   SREFL_HOST_SPHERE_COUNT       spheres drawn, >= 1
//   SREFL_HOST_SPHERE_TERM        the method's function (srefl_sphere_irradiance_exact or _paper),
//                                 whose file the host puts before this one
//   SREFL_HOST_SPHERE_UNBLOCKED(F, L, light, k, e)  the term e of sphere k as it reaches F: e
//                                 itself, or 0 where another object stands in its path
//   SREFL_HOST_BINDING_SPHERES, SREFL_HOST_BINDING_SPHERE_PAIRS   the blocks' bindings

SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_SPHERE_PAIRS) SreflSpherePairs {
    // Per light x sphere (p = light x SREFL_HOST_SPHERE_COUNT + sphere): xy = the floor point below
    // the center, z = rho_c^2; past rho_c, E < epsilon E_peak (ref::sphere_cutoff_radius), so the
    // solve is skipped. The floor map uses no cutoff (rho_c^2 = 3e38); the camera view epsilon 1e-3.
    vec4 srefl_sphere_cutoff[SREFL_HOST_LIGHT_COUNT * SREFL_HOST_SPHERE_COUNT];
};

SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_SPHERES) SreflSpheres {
    vec4 srefl_sphere_center[SREFL_HOST_SPHERE_COUNT];  // xyz: C, w: r
    vec4 srefl_sphere_material[SREFL_HOST_SPHERE_COUNT];  // x: R
};

// (E, how many spheres light F): the count lets the map pass see one patch's edge inside another.
vec2 srefl_floor_spheres(vec3 F, vec3 L, float I, int light) {
    vec2 E = vec2(0.0);
    for (int k = 0; k < SREFL_HOST_SPHERE_COUNT; ++k) {
        vec4 cut = srefl_sphere_cutoff[light * SREFL_HOST_SPHERE_COUNT + k];
        vec2 d = F.xz - cut.xy;
        // Past rho_c, skip the solve: GPUs branch over it for whole groups of far fragments.
        // llvmpipe runs both sides of an if under a mask and saves nothing (measured; a 0-or-1
        // turn loop, which it does skip, costs more than it saves: 19 against 16.7 ms at 1080p).
        if (dot(d, d) > cut.z) continue;
        float e = SREFL_HOST_SPHERE_TERM(F, L, I, srefl_sphere_center[k].xyz, srefl_sphere_center[k].w,
                                    srefl_sphere_material[k].x);
        e = SREFL_HOST_SPHERE_UNBLOCKED(F, L, light, k, e);
        E += vec2(e, e > 0.0 ? 1.0 : 0.0);
    }
    return E;
}
