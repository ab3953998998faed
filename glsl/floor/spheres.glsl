// The project's floor shader, part for mirror spheres: their uniforms and their sum.
// Compiled in only when the scene has spheres; positions are relative to the floor map's origin.
// Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_LIGHT_COUNT        lights, >= 1
//   SREFL_HOST_SPHERE_COUNT       spheres drawn, >= 1
//   SREFL_HOST_SPHERE_TERM(F, L, I, light, k)  E of sphere k under light `light`: the method's
//                                 function (srefl_sphere_irradiance_exact or _paper) or a precomputed
//                                 field's read (docs/interface.md), whose file the host puts first
//   SREFL_HOST_SPHERE_UNBLOCKED(F, L, light, k, e)  the term e of sphere k as it reaches F: e
//                                 itself, or 0 where another object stands in its path
//   SREFL_HOST_BINDING_SPHERES, SREFL_HOST_BINDING_SPHERE_PAIRS   the blocks' bindings

#include "floor/floor_term.glsl"
#include "floor/sphere_blocks.glsl"

// (E, how many spheres light F, which: floor/floor_term.glsl): they let the map pass see one patch's edge inside another.
vec3 srefl_floor_spheres(vec3 F, vec3 L, float I, int light) {
    vec3 E = vec3(0.0);
    for (int k = 0; k < SREFL_HOST_SPHERE_COUNT; ++k) {
        vec4 cut = srefl_sphere_cutoff[light * SREFL_HOST_SPHERE_COUNT + k];
        vec2 d = F.xz - cut.xy;
        // Past rho_c, skip the solve: GPUs branch over it for whole groups of far fragments.
        // llvmpipe runs both sides of an if under a mask and saves nothing (measured; a 0-or-1
        // turn loop, which it does skip, costs more than it saves: 19 against 16.7 ms at 1080p).
        if (dot(d, d) > cut.z) continue;
        float e = SREFL_HOST_SPHERE_TERM(F, L, I, light, k);
        e = SREFL_HOST_SPHERE_UNBLOCKED(F, L, light, k, e);
        E += srefl_floor_term(e, light, 512 + k);
    }
    return E;
}
