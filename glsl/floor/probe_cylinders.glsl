// The probe pass's part for mirror cylinders (their outer side surface): their sum at a receiver
// (F, N) of any orientation, and whether F is inside one (docs/physics.md, "Cylinder" and "Any
// receiver"). The block is floor/cylinders.glsl's, which the host puts before this file. The exact
// form under both methods; a light of a size: the host's SREFL_HOST_CYLINDER_RECEIVER_TERM(F, N,
// L, I, light, k), the form for it (the reference's paper form, host/reference/floor_map.cpp).
// Interface: docs/interface.md.
// Host inputs: SREFL_HOST_CYLINDER_COUNT (>= 1) and SREFL_HOST_CYLINDER_UNBLOCKED, as floor/cylinders.glsl.

// light: the light's index (the term's, for SREFL_HOST_CYLINDER_UNBLOCKED).
float srefl_probe_cylinders(vec3 F, vec3 N, vec3 L, float I, int light) {
    float E = 0.0;
    for (int k = 0; k < SREFL_HOST_CYLINDER_COUNT; ++k) {
#ifdef SREFL_HOST_CYLINDER_RECEIVER_TERM
        float e = SREFL_HOST_CYLINDER_RECEIVER_TERM(F, N, L, I, light, k);
#else
        float e = srefl_cylinder_irradiance_exact_at(F, N, L, I, srefl_cylinder_center[k].xyz, srefl_cylinder_axis[k].xyz,
                                                     srefl_cylinder_center[k].w, srefl_cylinder_axis[k].w,
                                                     srefl_cylinder_material[k].x);
#endif
        e = SREFL_HOST_CYLINDER_UNBLOCKED(F, L, light, k, e);
#ifdef SREFL_HOST_CONCAVE_CYLINDERS
        int paths;
        e = srefl_floor_cylinder_faces(F, N, L, I, light, k, e, paths);
#endif
        E += e;
    }
    return E;
}

// F inside a cylinder (closer to its axis than r, within its height): 0 (contract, "Light on any
// surface"), as the reference's test.
bool srefl_probe_inside_cylinders(vec3 F) {
    for (int k = 0; k < SREFL_HOST_CYLINDER_COUNT; ++k) {
        vec3 w = F - srefl_cylinder_center[k].xyz;
        float along = dot(w, srefl_cylinder_axis[k].xyz);
        vec3 off = w - along * srefl_cylinder_axis[k].xyz;
        float r = srefl_cylinder_center[k].w;
#ifdef SREFL_HOST_CONCAVE_CYLINDERS
        if (int(srefl_cylinder_material[k].y) != 0) continue;  // a ring's or a cup's inside is lit
#endif
        if (abs(along) <= 0.5 * srefl_cylinder_axis[k].w && dot(off, off) < r * r) return true;
    }
    return false;
}
