// The project's floor shader, part for mirror cones (their outer side surface): their block and
// their sum. Compiled in only when the scene has cones; the exact form under both methods (the
// paper has no construction for a cone: docs/physics.md "Cones"), and under a light of a radius
// the point formula at the light's center. Positions are relative to the floor map's origin.
// Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_CONE_COUNT      cones drawn, >= 1
//   SREFL_HOST_BINDING_CONES   SreflCones' binding (host/shader_interface.hpp)
//   SREFL_HOST_CONE_UNBLOCKED(F, L, light, k, e)  the term e of cone k as it reaches F: e itself,
//                              or scaled by Fresnel's factor at its reflection point

#include "lib/cone_irradiance_exact.glsl"
#include "floor/floor_term.glsl"
SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_CONES) SreflCones {
    vec4 srefl_cone_center[SREFL_HOST_CONE_COUNT];    // xyz: C, w: r0 (at C - axis h/2)
    vec4 srefl_cone_axis[SREFL_HOST_CONE_COUNT];      // xyz: unit axis, w: height h
    vec4 srefl_cone_material[SREFL_HOST_CONE_COUNT];  // x: R, y: r1 (at C + axis h/2)
};

// (E, how many cones light F, which: floor/floor_term.glsl).
vec3 srefl_floor_cones(vec3 F, vec3 L, float I, int light) {
    vec3 E = vec3(0.0);
    for (int k = 0; k < SREFL_HOST_CONE_COUNT; ++k) {
        float e = srefl_cone_irradiance_exact(F, L, I, srefl_cone_center[k].xyz, srefl_cone_axis[k].xyz,
                                              srefl_cone_center[k].w, srefl_cone_material[k].y, srefl_cone_axis[k].w,
                                              srefl_cone_material[k].x);
        E += srefl_floor_term(SREFL_HOST_CONE_UNBLOCKED(F, L, light, k, e), light, 2048 + k);
    }
    return E;
}
