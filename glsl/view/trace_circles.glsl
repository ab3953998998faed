// The camera view's rays against the mirror discs (both faces mirror). The block is floor/circles.glsl's.
// Host inputs: SREFL_HOST_CIRCLE_COUNT (>= 1).
void srefl_trace_circles(vec3 o, vec3 d, int skip, float t0, inout SreflTraceHit h) {
    for (int k = 0; k < SREFL_HOST_CIRCLE_COUNT; ++k) {
        if (k == skip) continue;
        vec3 n = srefl_circle_normal[k].xyz;
        float dn = dot(d, n);
        if (dn == 0.0) continue;
        vec3 P = srefl_circle_center[k].xyz;
        float t = dot(P - o, n) / dn;
        if (!(t > t0)) continue;
        vec3 q = o + t * d - P;
        float r = srefl_circle_center[k].w;
        if (dot(q, q) > r * r) continue;
        srefl_trace_keep(h, t, dn < 0.0 ? n : -n, SREFL_TRACE_MIRROR, k, srefl_circle_normal[k].w);
    }
}
