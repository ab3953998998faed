// The floor shader's light radii: compiled in only when some drawn light has a size (a scene of
// point lights declares none of it). Interface: docs/interface.md.
// Host inputs:
//   SREFL_HOST_LIGHT_COUNT           lights, >= 1
//   SREFL_HOST_BINDING_LIGHT_SIZES   SreflLightSizes' binding (host/shader_interface.hpp)

SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_LIGHT_SIZES) SreflLightSizes {
    vec4 srefl_light_size[SREFL_HOST_LIGHT_COUNT];  // x: rho, the light sphere's radius (0: a point); yzw: 0
};
