// The camera view's rays against the mirror polygons (convex, either winding, both faces mirror).
// The block is floor/polygons.glsl's. Host inputs: SREFL_HOST_POLYGON_COUNT (>= 1).
void srefl_trace_polygons(vec3 o, vec3 d, int skip, float t0, inout SreflTraceHit h) {
    for (int k = 0; k < SREFL_HOST_POLYGON_COUNT; ++k) {
        int id = 2 * SREFL_TRACE_KIND_IDS + k;
        if (id == skip) continue;
        vec3 n = srefl_polygon_normal[k].xyz;
        float dn = dot(d, n);
        if (dn == 0.0) continue;
        float t = dot(srefl_polygon_plane[k].xyz - o, n) / dn;
        if (!(t > t0 && t < h.t)) continue;
        vec3 S = o + t * d;
        int count = int(srefl_polygon_plane[k].w);
        // Inside a convex outline: on one side of every edge (either winding).
        float lo = 1.0, hi = -1.0;
        for (int i = 0; i < 16; ++i) {
            if (i >= count) break;
            vec3 a = srefl_polygon_vertex[16 * k + i].xyz;
            vec3 b = srefl_polygon_vertex[16 * k + (i + 1 == count ? 0 : i + 1)].xyz;
            float side = dot(cross(b - a, S - a), n);
            lo = min(lo, side);
            hi = max(hi, side);
        }
        if (lo < 0.0 && hi > 0.0) continue;
        srefl_trace_keep(h, t, dn < 0.0 ? n : -n, SREFL_TRACE_MIRROR, id, srefl_polygon_normal[k].w);
    }
}
