// The drop-in GLSL library (glsl/), embedded at build time by tools/embed_glsl.cmake.
#pragma once
#include <map>
#include <string>

namespace srefl {

// Every file under glsl/, keyed by its path relative to glsl/ (e.g. "lib/point_irradiance.glsl").
const std::map<std::string, std::string>& glsl_sources();

}  // namespace srefl
