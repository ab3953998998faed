// The camera view's rays against the mirror spheres: the outer face a mirror, the inside dark.
// The block is floor/spheres.glsl's. Host inputs: SREFL_HOST_SPHERE_COUNT (>= 1).
void srefl_trace_spheres(vec3 o, vec3 d, int skip, float t0, inout SreflTraceHit h) {
    for (int k = 0; k < SREFL_HOST_SPHERE_COUNT; ++k) {
        int id = SREFL_TRACE_KIND_IDS + k;
        if (id == skip) continue;
        vec3 C = srefl_sphere_center[k].xyz;
        float r = srefl_sphere_center[k].w;
        vec2 t = srefl_trace_sphere_roots(o, d, C, r);
        float at = t.x > t0 ? t.x : t.y;
        if (!(at > t0)) continue;
        vec3 n = (o + at * d - C) / r;
        bool mirror = dot(n, d) < 0.0;
        srefl_trace_keep(h, at, mirror ? n : -n, mirror ? SREFL_TRACE_MIRROR : SREFL_TRACE_DARK, id,
                         srefl_sphere_material[k].x);
    }
}
