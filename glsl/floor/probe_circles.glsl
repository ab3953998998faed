// The probe pass's part for mirror discs: their sum at a receiver (F, N) of any orientation
// (docs/physics.md, "Any receiver"). The blocks are floor/circles.glsl's, which the host puts
// before this file. Every disc takes the exact inverse test, under both methods: the floor
// shader's characteristic points are the floor's circle, and for a flat mirror the paper's form
// is the exact lit region anyway. Interface: docs/interface.md.
// Host inputs: SREFL_HOST_CIRCLE_COUNT (>= 1) and SREFL_HOST_CIRCLE_UNBLOCKED, as floor/circles.glsl.

// light: the light's index (the term's, for SREFL_HOST_CIRCLE_UNBLOCKED).
float srefl_probe_circles(vec3 F, vec3 N, vec3 L, float I, int light) {
    float E = 0.0;
    for (int k = 0; k < SREFL_HOST_CIRCLE_COUNT; ++k) {
        float e = srefl_circle_irradiance_exact_at(F, N, L, I, srefl_circle_center[k].xyz, srefl_circle_normal[k].xyz,
                                                   srefl_circle_center[k].w, srefl_circle_normal[k].w);
        E += SREFL_HOST_CIRCLE_UNBLOCKED(F, L, light, k, e);
    }
    return E;
}
