// The probe pass's part for flat convex mirror polygons: their sum at a receiver (F, N) of any
// orientation (docs/physics.md, "Polygon" and "Any receiver"). The block is floor/polygons.glsl's,
// which the host puts before this file. Point lights: the exact inverse test under both methods
// (for a flat mirror the paper's construction is the same lit set); where a light has a size, the
// host's term is that kind's closed form. Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_POLYGON_COUNT                                polygons drawn, >= 1
//   SREFL_HOST_PROBE_POLYGON_TERM(F, N, L, I, light, V, k)  E of polygon k (vertices V) for the
//                                                           light of index `light`

float srefl_probe_polygons(vec3 F, vec3 N, vec3 L, float I, int light) {
    float E = 0.0;
    for (int k = 0; k < SREFL_HOST_POLYGON_COUNT; ++k) {
        vec4 V[16];
        for (int i = 0; i < 16; ++i) V[i] = srefl_polygon_vertex[16 * k + i];
        float e = SREFL_HOST_PROBE_POLYGON_TERM(F, N, L, I, light, V, k);
        E += SREFL_HOST_POLYGON_UNBLOCKED(F, L, light, k, e);
    }
    return E;
}
