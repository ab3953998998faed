// The probe pass's part for mirror discs: their sum at a receiver (F, N) of any orientation
// (docs/physics.md, "Any receiver"). The blocks are floor/circles.glsl's, which the host puts
// before this file. With point lights every disc takes the exact inverse test, under both
// methods: the floor shader's characteristic points are the floor's circle, and for a flat mirror
// the paper's form is the exact lit region anyway. Where a light has a size, the host's term is
// the disc's closed form for it. Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_CIRCLE_COUNT                          discs drawn, >= 1 (as floor/circles.glsl)
//   SREFL_HOST_PROBE_CIRCLE_TERM(F, N, L, I, light, k)  E of disc k for the light of index `light`,
//                                                    whose function's file the host puts before this one
//   SREFL_HOST_CIRCLE_UNBLOCKED                      as floor/circles.glsl

// light: the light's index (the term's, for the size and SREFL_HOST_CIRCLE_UNBLOCKED).
float srefl_probe_circles(vec3 F, vec3 N, vec3 L, float I, int light) {
    float E = 0.0;
    for (int k = 0; k < SREFL_HOST_CIRCLE_COUNT; ++k) {
        float e = SREFL_HOST_PROBE_CIRCLE_TERM(F, N, L, I, light, k);
        E += SREFL_HOST_CIRCLE_UNBLOCKED(F, L, light, k, e);
    }
    return E;
}
