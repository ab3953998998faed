// The floor's and the probe's Fresnel factors (docs/physics.md "Fresnel"): a term e of an object
// with Fresnel is scaled by F(theta), theta the angle of incidence at its reflection point for
// the light's center L (a light with a size: the centre path, its cone's axis). Compiled in only
// where some drawn object has Fresnel; each kind's hook (SREFL_HOST_<KIND>_UNBLOCKED) wraps its
// term in the kind's function here. Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_FRESNEL_COUNT   vec4s of SreflFresnel, one per drawn object of each kind with Fresnel
//   SREFL_HOST_FRESNEL(f, c)   F(theta) of the object's vec4 f (x: 0 none, 1 Schlick, 2 complex;
//                              y: r0 or n; z: k) at c = cos(theta): the formulas the scene uses
//   SREFL_HOST_FRESNEL_FLAT, _SPHERE, _CYLINDER   defined where a kind of that shape has Fresnel
//   SREFL_HOST_BINDING_FRESNEL  SreflFresnel's binding (host/shader_interface.hpp)
#ifndef SREFL_FLOOR_FRESNEL
#define SREFL_FLOOR_FRESNEL
SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_FRESNEL) SreflFresnel {
    vec4 srefl_fresnel[SREFL_HOST_FRESNEL_COUNT];
};

#ifdef SREFL_HOST_FRESNEL_FLAT
// A flat mirror through P with unit normal n: cos(theta) = |n.(F - L')|/|F - L'|, L' the virtual
// light (no solve: exact per fragment).
float srefl_floor_fresnel_virtual(float e, vec3 F, vec3 Lv, vec3 n, int i) {
    if (!(e > 0.0)) return e;
    vec3 d = F - Lv;
    return e * SREFL_HOST_FRESNEL(srefl_fresnel[i], abs(dot(n, d)) / length(d));
}
float srefl_floor_fresnel_flat(float e, vec3 F, vec3 L, vec3 P, vec3 n, int i) {
    return e > 0.0 ? srefl_floor_fresnel_virtual(e, F, srefl_mirror_virtual_light(L, P, n), n, i) : e;
}
#endif

// A curved mirror: S (xyz; w = 1 where found) and the unit normal m there: cos(theta) = m.(L - S)/|L - S|.
float srefl_floor_fresnel_at(float e, vec3 L, vec4 S, vec3 m, int i) {
    if (!(e > 0.0) || S.w == 0.0) return e;
    vec3 d = L - S.xyz;
    return e * SREFL_HOST_FRESNEL(srefl_fresnel[i], clamp(abs(dot(m, d)) / length(d), 0.0, 1.0));
}

#ifdef SREFL_HOST_FRESNEL_SPHERE
float srefl_floor_fresnel_sphere(float e, vec3 F, vec3 L, vec3 C, float r, int i) {
    if (!(e > 0.0)) return e;
    vec4 S = srefl_sphere_reflection_point(F, L, C, r);
    return srefl_floor_fresnel_at(e, L, S, (S.xyz - C) / r, i);
}
#endif

#ifdef SREFL_HOST_FRESNEL_CYLINDER
float srefl_floor_fresnel_cylinder(float e, vec3 F, vec3 L, vec3 C, vec3 axis, float r, float h, int i) {
    if (!(e > 0.0)) return e;
    vec4 S = srefl_cylinder_reflection_point(F, L, C, axis, r, h);
    vec3 w = S.xyz - C;
    return srefl_floor_fresnel_at(e, L, S, normalize(w - dot(w, axis) * axis), i);
}
#endif
#endif
