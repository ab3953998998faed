// The probe pass's part for mirror cones (their outer side surface): their sum at a receiver
// (F, N) of any orientation, and whether F is inside one (docs/physics.md, "Cones" and "Any
// receiver"). The block is floor/cones.glsl's, which the host puts before this file. The exact
// form under both methods, as the reference's. Interface: docs/interface.md.
// Host inputs: SREFL_HOST_CONE_COUNT (>= 1) and SREFL_HOST_CONE_UNBLOCKED, as floor/cones.glsl.

// light: the light's index (the term's, for SREFL_HOST_CONE_UNBLOCKED).
float srefl_probe_cones(vec3 F, vec3 N, vec3 L, float I, int light) {
    float E = 0.0;
    for (int k = 0; k < SREFL_HOST_CONE_COUNT; ++k) {
        float e = srefl_cone_irradiance_exact_at(F, N, L, I, srefl_cone_center[k].xyz, srefl_cone_axis[k].xyz,
                                                 srefl_cone_center[k].w, srefl_cone_material[k].y, srefl_cone_axis[k].w,
                                                 srefl_cone_material[k].x);
        E += SREFL_HOST_CONE_UNBLOCKED(F, L, light, k, e);
    }
    return E;
}

// F inside a cone (within its height, closer to the axis than the radius there): 0 (contract,
// "Light on any surface"), as the reference's test.
bool srefl_probe_inside_cones(vec3 F) {
    for (int k = 0; k < SREFL_HOST_CONE_COUNT; ++k) {
        vec3 w = F - srefl_cone_center[k].xyz;
        float along = dot(w, srefl_cone_axis[k].xyz);
        vec3 off = w - along * srefl_cone_axis[k].xyz;
        float h = srefl_cone_axis[k].w, r0 = srefl_cone_center[k].w;
        float r = r0 + (srefl_cone_material[k].y - r0) * (along / h + 0.5);
        if (abs(along) <= 0.5 * h && dot(off, off) < r * r) return true;
    }
    return false;
}
