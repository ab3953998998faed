// srefl's constants: pi and its kin, written once for the library and the host's shaders.
// Each is the float32 nearest to the constant, as the literals it replaces were (3.14159265 and
// 3.14159265358979 are the same float), so no shader's result changes by a bit.
// One literal is not SREFL_HALF_PI on purpose: the exact sphere's rays under a light of a size keep
// 1.5707963, the float just below pi/2 (the nearest, SREFL_HALF_PI, lies above pi/2, where tan
// turns negative), so their guards keep tan finite and positive. (This file goes into every
// shader: its comment names no file of the light-size code, which a point-light shader must not
// hold, tests/unit/test_shader_compose.cpp.)
// Error: float32 0 (abs 0 over the five constants against the floats nearest their values); model
//   0 (exact); measured by HeaderErrors_GL.constants
#ifndef SREFL_CONSTANTS
#define SREFL_CONSTANTS
#define SREFL_PI 3.14159265358979
#define SREFL_HALF_PI 1.57079632679490
#define SREFL_TWO_PI 6.28318530717959
#define SREFL_THIRD_PI 1.04719755119660
#define SREFL_INV_PI 0.318309886183791
#define SREFL_TWO_THIRDS_INV_PI 0.212206590789194  // 2/(3 pi): a half-disc segment's moment
#endif
