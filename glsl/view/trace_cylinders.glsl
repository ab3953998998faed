// The camera view's rays against the mirror cylinders' side surfaces: the faces that mirror (the
// outer face; where SREFL_HOST_CONCAVE_CYLINDERS, as the cylinder's side says: 0 outer, 1 inner,
// 2 both) mirrors, the other face dark; the first root within the height counts. A ray leaving
// an inner face (skip = -2 - id) stays inside the infinite cylinder until it leaves it, so it can
// meet that cylinder again only on its inner face: its entering roots are skipped (the one at the
// reflection point itself among them, whatever its rounding). The block is floor/cylinders.glsl's.
// Host inputs: SREFL_HOST_CYLINDER_COUNT (>= 1), SREFL_HOST_CONCAVE_CYLINDERS (defined where
// some cylinder mirrors on its inner face).
void srefl_trace_cylinders(vec3 o, vec3 d, int skip, float t0, inout SreflTraceHit h) {
    for (int k = 0; k < SREFL_HOST_CYLINDER_COUNT; ++k) {
        int id = 3 * SREFL_TRACE_KIND_IDS + k;
        if (id == skip) continue;
        vec3 a = srefl_cylinder_axis[k].xyz;
        float r = srefl_cylinder_center[k].w;
        vec3 oc = o - srefl_cylinder_center[k].xyz;
        vec3 dp = d - dot(d, a) * a;
        vec3 op = oc - dot(oc, a) * a;
        float A = dot(dp, dp);
        if (A == 0.0) continue;  // along the axis: the side is never met
        // A t^2 + 2 B t + C = 0, C = |op|^2 - r^2 taken as (|op| - r)(|op| + r).
        float B = dot(op, dp);
        float lp = length(op);
        float C = (lp - r) * (lp + r);
        float disc = B * B - A * C;
        if (disc < 0.0) continue;
        float s = sqrt(disc);
#ifdef SREFL_HOST_CONCAVE_CYLINDERS
        bool leaving_inner = skip == -2 - id;
        int side = int(srefl_cylinder_material[k].y);
#endif
        for (int i = 0; i < 2; ++i) {
            float t = (-B + (i == 0 ? -s : s)) / A;
            if (!(t > t0)) continue;
            vec3 S = oc + t * d;
            float along = dot(S, a);
            if (abs(along) > 0.5 * srefl_cylinder_axis[k].w) continue;
            vec3 n = (S - along * a) / r;
#ifdef SREFL_HOST_CONCAVE_CYLINDERS
            bool outer = dot(n, d) < 0.0;
            if (leaving_inner && outer) continue;
            bool mirror = outer ? side != 1 : side != 0;
            srefl_trace_keep(h, t, outer ? n : -n, mirror ? SREFL_TRACE_MIRROR : SREFL_TRACE_DARK, outer ? id : -2 - id,
                             srefl_cylinder_material[k].x);
#else
            bool mirror = dot(n, d) < 0.0;
            srefl_trace_keep(h, t, mirror ? n : -n, mirror ? SREFL_TRACE_MIRROR : SREFL_TRACE_DARK, id,
                             srefl_cylinder_material[k].x);
#endif
            break;
        }
    }
}
