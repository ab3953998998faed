// The bench's own shaders (host/bench/*.glsl), embedded at build time by tools/embed_glsl.cmake.
#pragma once
#include <map>
#include <string>

namespace srefl {

// Every .glsl file of host/bench, keyed by its name (e.g. "pbr_floor.frag.glsl").
const std::map<std::string, std::string>& bench_glsl_sources();

}  // namespace srefl
