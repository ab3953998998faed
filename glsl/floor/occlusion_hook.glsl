// The floor shader's occlusion hook, declared before the kinds' loops that call it (through
// their SREFL_HOST_..._UNBLOCKED macros) and defined in glsl/floor/occlusion.glsl after the
// blocks it reads. Compiled in only where some object may block another's light
// (docs/physics.md "Occlusion"). Interface: docs/interface.md.

// e, or 0 where the path L -> S -> F of term `term` meets one of its blockers. S.w = 0: no
// reflection point, not blocked.
float srefl_floor_unblocked(float e, vec3 L, vec4 S, vec3 F, int term);
