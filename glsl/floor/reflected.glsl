// The project's floor shader: the reflected irradiance at a floor point, every light's
// reflection off every object added. Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_LIGHT_COUNT               lights, >= 1
//   SREFL_HOST_OBJECT_TERMS(F, L, I, light)  the sum of the per-kind parts compiled in
//   SREFL_HOST_DIRECT_LIGHT              defined: adds the lights' own irradiance (srefl bench's
//                                        baseline: the floor an app draws anyway)
//   SREFL_HOST_BINDING_LIGHTS            SreflLights' binding (host/shader_interface.hpp)

SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_LIGHTS) SreflLights {
    vec4 srefl_light[SREFL_HOST_LIGHT_COUNT];  // xyz: position relative to the origin, w: I [W/sr]
};

// (E(F) [W/m^2], how many light x object terms are nonzero, which: floor/floor_term.glsl) at
// floor point F (relative to the origin). The map pass refines a pixel where the count or which
// varies over it: an edge of any term, even one inside another object's lit area or one that
// meets another term's edge.
vec3 srefl_floor_reflected_terms(vec3 F) {
    vec3 E = vec3(0.0);
    // One light: its trip written out, no loop. A GPU compiler may keep a one-trip loop around a
    // long body (Mesa's unroller has a size limit), and then weighs it as several trips.
#if SREFL_HOST_LIGHT_COUNT == 1
    {
        const int k = 0;
#else
    for (int k = 0; k < SREFL_HOST_LIGHT_COUNT; ++k) {
#endif
        E += SREFL_HOST_OBJECT_TERMS(F, srefl_light[k].xyz, srefl_light[k].w, k);
#ifdef SREFL_HOST_DIRECT_LIGHT
        E.x += srefl_point_irradiance(F, srefl_light[k].xyz, srefl_light[k].w);  // bench baseline only
#endif
    }
    return E;
}

// E(F) [W/m^2] at floor point F (relative to the origin).
float srefl_floor_reflected(vec3 F) {
    return srefl_floor_reflected_terms(F).x;
}
