// Every shader the project composes, for every variant that matters, so that a test can run each
// through glslang for every target (tests/glsl/). A new shader is added here once.
#pragma once
#include "compose/shader_compose.hpp"

#include <string>
#include <vector>

namespace srefl {

struct CatalogShader {
    std::string name;   // e.g. "floor_map.exact.c1s0l1"
    std::string stage;  // glslang's stage name: "vert", "frag", "comp"
    std::string source; // complete, #version first
};

std::vector<CatalogShader> shader_catalog(Target target);
// The compute shaders (glsl/splat/*.comp.glsl), for their own targets (ComputeTarget).
std::vector<CatalogShader> compute_shader_catalog(ComputeTarget target);

}  // namespace srefl
