// The floor's and the probe's Fresnel factors (docs/physics.md "Fresnel"): a term e of an object
// with Fresnel is scaled by F(theta), theta the angle of incidence at its reflection point for
// the light's center L (a light with a size: the centre path, its cone's axis). Compiled in only
// where some drawn object has Fresnel; each kind's hook (SREFL_HOST_<KIND>_UNBLOCKED) wraps its
// term in the kind's function here. Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_FRESNEL_COUNT   vec4s of SreflFresnel, one per drawn object of each kind with Fresnel
//   SREFL_HOST_FRESNEL(f, c)   F(theta) of the object's vec4 f (x: 0 none, 1 Schlick, 2 complex;
//                              y: r0 or n; z: k) at c = cos(theta): the formulas the scene uses
// The kinds' factors are in floor/fresnel_flat.glsl, fresnel_sphere.glsl, fresnel_cylinder.glsl,
// each composed in only where a kind of that shape has Fresnel.
//   SREFL_HOST_BINDING_FRESNEL  SreflFresnel's binding (host/shader_interface.hpp)
#ifndef SREFL_FLOOR_FRESNEL
#define SREFL_FLOOR_FRESNEL
SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_FRESNEL) SreflFresnel {
    vec4 srefl_fresnel[SREFL_HOST_FRESNEL_COUNT];
};
#endif
