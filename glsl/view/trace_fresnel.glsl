// The camera view's Fresnel factor at a mirror (docs/physics.md "Fresnel", "The camera's view"):
// F(theta) of the object the ray meets, theta between the ray and the mirror's normal. The factors
// are the floor's (floor/fresnel.glsl: SreflFresnel, one vec4 per object of each kind with Fresnel).
// Host inputs: SREFL_HOST_TRACE_FRESNEL_AT  ivec4: where each kind's objects (circles, spheres,
//   polygons, cylinders) start in SreflFresnel, -1 for a kind with none;
//   SREFL_HOST_TRACE_FRESNEL_CONES_AT  the cones' start, where they have Fresnel.
#ifndef SREFL_GUARD_TRACE_FRESNEL
#define SREFL_GUARD_TRACE_FRESNEL
#include "view/trace_hit.glsl"
#include "floor/fresnel.glsl"
#ifndef SREFL_HOST_TRACE_FRESNEL_CONES_AT
#define SREFL_HOST_TRACE_FRESNEL_CONES_AT -1
#endif

// id: the hit's object id (view/trace_hit.glsl; -2 - id for an inner face); c = cos(theta) in [0, 1].
float srefl_trace_fresnel(int id, float c) {
    int i = id < -1 ? -2 - id : id;
    int kind = i / SREFL_TRACE_KIND_IDS;
    ivec4 starts = SREFL_HOST_TRACE_FRESNEL_AT;
    int at = kind < 4 ? starts[kind] : SREFL_HOST_TRACE_FRESNEL_CONES_AT;
    return at < 0 ? 1.0 : SREFL_HOST_FRESNEL(srefl_fresnel[at + i - kind * SREFL_TRACE_KIND_IDS], c);
}
#endif
