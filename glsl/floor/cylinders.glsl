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
//   SREFL_HOST_CONCAVE_CYLINDERS   defined where some cylinder mirrors on its inner face: then
//                                  srefl_floor_cylinder_faces below, with SREFL_HOST_SELF_OCCLUSION
//                                  (true or false) and SREFL_HOST_CYLINDER_PATH_UNBLOCKED(F, L, light,
//                                  k, e, S), a path's e as it reaches F past the other objects

#include "floor/floor_term.glsl"
SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_CYLINDERS) SreflCylinders {
    vec4 srefl_cylinder_center[SREFL_HOST_CYLINDER_COUNT];    // xyz: C, w: r
    vec4 srefl_cylinder_axis[SREFL_HOST_CYLINDER_COUNT];      // xyz: unit axis, w: height h
    vec4 srefl_cylinder_material[SREFL_HOST_CYLINDER_COUNT];  // x: R, y: side (0 outer, 1 inner, 2 both)
};

#ifdef SREFL_HOST_CONCAVE_CYLINDERS
// Cylinder k's term at the receiver (F, N) by its faces (docs/physics.md "Concave faces"): the
// outer face's e_outer (as the kind's loop found it, already past the other objects) where the side
// has it, plus each lit inner path past the other objects; paths counts the lit ones (the term's
// weight in the edge test takes it, so a pixel across a fold of the caustic refines). A light
// with a size lights the inner face from its center.
float srefl_floor_cylinder_faces(vec3 F, vec3 N, vec3 L, float I, int light, int k, float e_outer, out int paths) {
    int side = int(srefl_cylinder_material[k].y);
    vec3 V = L - srefl_cylinder_center[k].xyz;
    vec3 Vp = V - dot(V, srefl_cylinder_axis[k].xyz) * srefl_cylinder_axis[k].xyz;
    bool sees_outer = dot(Vp, Vp) > srefl_cylinder_center[k].w * srefl_cylinder_center[k].w;
    float e = side == 1 || !sees_outer ? 0.0 : e_outer;
    paths = e > 0.0 ? 1 : 0;
    if (side == 0) return e;
    vec4 path[4];
    int n = srefl_cylinder_inner_paths(F, N, L, I, srefl_cylinder_center[k].xyz, srefl_cylinder_axis[k].xyz,
                                       srefl_cylinder_center[k].w, srefl_cylinder_axis[k].w,
                                       srefl_cylinder_material[k].x, SREFL_HOST_SELF_OCCLUSION, path);
    for (int i = 0; i < 4; ++i) {
        if (i >= n) break;
        float ei = SREFL_HOST_CYLINDER_PATH_UNBLOCKED(F, L, light, k, path[i].w, path[i].xyz);
        e += ei;
        paths += ei > 0.0 ? 1 : 0;
    }
    return e;
}
#endif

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
#ifdef SREFL_HOST_CONCAVE_CYLINDERS
        int paths;
        e = srefl_floor_cylinder_faces(F, vec3(0.0, 1.0, 0.0), L, I, light, k, e, paths);
        E += srefl_floor_term(e, light, 1536 + k + 4096 * paths);
#else
        E += srefl_floor_term(e, light, 1536 + k);
#endif
    }
    return E;
}
