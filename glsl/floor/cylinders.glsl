// The project's floor shader, part for mirror cylinders (their outer side surface): their block
// and their sum. Compiled in only when the scene has cylinders; the exact form under both methods
// (the paper has no construction for a cylinder: docs/physics.md "Cylinder"). Positions are
// relative to the floor map's origin. Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_CYLINDER_COUNT      cylinders drawn, >= 1
//   SREFL_HOST_CYLINDER_UNBLOCKED(F, L, light, k, e)  the term e of cylinder k as it reaches F:
//                                  e itself, or 0 where another object stands in its path
//   SREFL_HOST_BINDING_CYLINDERS   SreflCylinders' binding (host/shader_interface.hpp)
//   SREFL_HOST_CYLINDER_TERM(F, N, L, I, light, k)  defined where a light has a size: cylinder k's
//                                  form for it (else the exact point form)

#include "floor/floor_term.glsl"
SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_CYLINDERS) SreflCylinders {
    vec4 srefl_cylinder_center[SREFL_HOST_CYLINDER_COUNT];    // xyz: C, w: r
    vec4 srefl_cylinder_axis[SREFL_HOST_CYLINDER_COUNT];      // xyz: unit axis, w: height h
    vec4 srefl_cylinder_material[SREFL_HOST_CYLINDER_COUNT];  // x: R
};

// (E, how many cylinders light F, which: floor/floor_term.glsl): they let the map pass see one patch's edge inside another.
vec3 srefl_floor_cylinders(vec3 F, vec3 L, float I, int light) {
    vec3 E = vec3(0.0);
#if SREFL_HOST_CYLINDER_COUNT == 1
    {  // one trip written out (floor/reflected.glsl says why)
        const int k = 0;
#else
    for (int k = 0; k < SREFL_HOST_CYLINDER_COUNT; ++k) {
#endif
#ifdef SREFL_HOST_CYLINDER_TERM
        float e = SREFL_HOST_CYLINDER_TERM(F, vec3(0.0, 1.0, 0.0), L, I, light, k);
#else
        float e = srefl_cylinder_irradiance_exact(F, L, I, srefl_cylinder_center[k].xyz, srefl_cylinder_axis[k].xyz,
                                                  srefl_cylinder_center[k].w, srefl_cylinder_axis[k].w,
                                                  srefl_cylinder_material[k].x);
#endif
        e = SREFL_HOST_CYLINDER_UNBLOCKED(F, L, light, k, e);
        E += srefl_floor_term(e, light, 1536 + k);
    }
    return E;
}
