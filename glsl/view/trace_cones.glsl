// The camera view's rays against the mirror cones' side surfaces (docs/physics.md "Cones"): the
// outer face a mirror, the inner face dark; the first root within the height and on the
// frustum's nappe counts. Along the ray o + t d (unit d), with q = o + t d - C split along the
// unit axis (z0 + t dz) and across it (op + t dp), the side is |op + t dp| = rho0 + t rho1, the
// frustum's radius at the ray's axial coordinate (k = (r1 - r0)/h, the radius' slope along the
// axis): A t^2 + 2 B t + C = 0 with A = |dp|^2 - rho1^2, B = op.dp - rho0 rho1,
// C = |op|^2 - rho0^2, taken as (|op| - rho0)(|op| + rho0); its roots as q/A and C/q,
// q = -B - sign(B) sqrt(B^2 - A C) (no cancellation; A -> 0, a ray along a generator, leaves C/q
// and an infinite root). The squared form's roots with a negative radius are the other nappe's.
// The outward normal at X: (u - k axis)/sqrt(1 + k^2), u the unit direction from the axis to X.
// The block is floor/cones.glsl's (xyz: C, w: r0; the unit axis, w: h; material x: R, y: r1).
// Host inputs: SREFL_HOST_CONE_COUNT (>= 1).
void srefl_trace_cones(vec3 o, vec3 d, int skip, float t0, inout SreflTraceHit h) {
    for (int k = 0; k < SREFL_HOST_CONE_COUNT; ++k) {
        int id = 4 * SREFL_TRACE_KIND_IDS + k;
        if (id == skip) continue;
        vec3 a = srefl_cone_axis[k].xyz;
        float height = srefl_cone_axis[k].w;
        float r0 = srefl_cone_center[k].w;
        float slope = (srefl_cone_material[k].y - r0) / height;
        vec3 oc = o - srefl_cone_center[k].xyz;
        float z0 = dot(oc, a), dz = dot(d, a);
        vec3 op = oc - z0 * a, dp = d - dz * a;
        float rho0 = r0 + slope * (z0 + 0.5 * height), rho1 = slope * dz;
        float A = dot(dp, dp) - rho1 * rho1;
        float B = dot(op, dp) - rho0 * rho1;
        float lp = length(op);
        float C = (lp - rho0) * (lp + rho0);
        float disc = B * B - A * C;
        if (disc < 0.0) continue;
        float q = -B - (B < 0.0 ? -1.0 : 1.0) * sqrt(disc);
        if (q == 0.0) continue;  // B = 0 = disc: the ray touches the apex's axis point, no surface
        vec2 t = vec2(q / A, C / q);
        if (t.x > t.y) t = t.yx;
        for (int i = 0; i < 2; ++i) {
            float ti = i == 0 ? t.x : t.y;
            // Past t0 and nearer than the nearest so far (which also drops the infinite root).
            if (!(ti > t0 && ti < h.t)) continue;
            if (abs(z0 + ti * dz) > 0.5 * height || rho0 + ti * rho1 < 0.0) continue;
            vec3 w = op + ti * dp;  // X's offset from the axis
            if (!(dot(w, w) > 0.0)) continue;  // the apex: no normal
            vec3 n = (normalize(w) - slope * a) * inversesqrt(1.0 + slope * slope);
            bool mirror = dot(n, d) < 0.0;
            srefl_trace_keep(h, ti, mirror ? n : -n, mirror ? SREFL_TRACE_MIRROR : SREFL_TRACE_DARK, id,
                             srefl_cone_material[k].x);
            break;
        }
    }
}
