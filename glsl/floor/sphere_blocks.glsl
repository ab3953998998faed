// The project's floor shader: the blocks of the mirror spheres, declared once for every part that
// reads them (floor/spheres.glsl and the others the host composes). Interface: docs/interface.md.
// Host inputs: SREFL_HOST_LIGHT_COUNT, SREFL_HOST_SPHERE_COUNT, and the bindings
// SREFL_HOST_BINDING_SPHERES, SREFL_HOST_BINDING_SPHERE_PAIRS.

SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_SPHERE_PAIRS) SreflSpherePairs {
    // Per light x sphere (p = light x SREFL_HOST_SPHERE_COUNT + sphere): xy = the floor point below
    // the center, z = rho_c^2; past rho_c, E < epsilon E_peak (ref::sphere_cutoff_radius), so the
    // solve is skipped. The floor map uses no cutoff (rho_c^2 = 3e38); the camera view epsilon 1e-3.
    // w = 1/c, c the center's height: the width of its light's peak (docs/interface.md says who reads it).
    vec4 srefl_sphere_cutoff[SREFL_HOST_LIGHT_COUNT * SREFL_HOST_SPHERE_COUNT];
};

SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_SPHERES) SreflSpheres {
    vec4 srefl_sphere_center[SREFL_HOST_SPHERE_COUNT];  // xyz: C, w: r
    vec4 srefl_sphere_material[SREFL_HOST_SPHERE_COUNT];  // x: R
};
