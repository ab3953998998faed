// The camera view's ray hits (view/trace.frag.glsl): the nearest surface along a ray, as
// host/reference/camera_view.cpp's nearest_hit finds it.
#ifndef SREFL_GUARD_TRACE_HIT
#define SREFL_GUARD_TRACE_HIT
const int SREFL_TRACE_NOTHING = 0;
const int SREFL_TRACE_FLOOR = 1;
const int SREFL_TRACE_LIGHT = 2;
const int SREFL_TRACE_MIRROR = 3;
const int SREFL_TRACE_DARK = 4;  // a face that is not a mirror: a closed surface's inside, a side's other face
// Object ids (a reflected ray skips the mirror it leaves): kind * SREFL_TRACE_KIND_IDS + index
// (the kinds in the draw list's order); -2 - id for an inner (concave) face, which a ray leaving
// it may meet again (its kind's trace then skips the object's entering roots only).
const int SREFL_TRACE_KIND_IDS = 1024;

struct SreflTraceHit {
    float t;      // along the ray
    vec3 n;       // a mirror's unit normal, on the ray's side
    int kind;     // SREFL_TRACE_*
    int id;       // the object's id (or -2 - id: its inner face), or the light's index
    float value;  // a mirror's reflectance, a light's radiance Le
};

// The nearer of h and a surface at t (t0 < t) of the given kind.
void srefl_trace_keep(inout SreflTraceHit h, float t, vec3 n, int kind, int id, float value) {
    if (t < h.t) h = SreflTraceHit(t, n, kind, id, value);
}

// The roots of |o + t d - C|^2 = r^2 for a unit d (Quilez's form: project, then subtract, so a
// far ray does not square large numbers): (near, far), or (-1, -1) for none.
vec2 srefl_trace_sphere_roots(vec3 o, vec3 d, vec3 C, float r) {
    vec3 oc = o - C;
    float b = dot(oc, d);
    vec3 q = oc - b * d;
    float h = r * r - dot(q, q);
    if (h < 0.0) return vec2(-1.0);
    h = sqrt(h);
    return vec2(-b - h, -b + h);
}
#endif
