// srefl's constants for the host: pi, written once (the shaders' are glsl/lib/constants.glsl).
// kPi is M_PI's value, the double nearest to pi, so no result changes by a bit; kPiLong is the
// long double nearest, for the long-double re-evaluation of the stability study.
#pragma once

namespace srefl {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr long double kPiLong = 3.141592653589793238462643383279502884L;

}  // namespace srefl
