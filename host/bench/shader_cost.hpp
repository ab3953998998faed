// The instruction count of a GLSL shader as a GPU's compiler would start from it (issue 15,
// item 3): glslangValidator -V (Vulkan GLSL 450 to SPIR-V), every loop marked for unrolling,
// spirv-opt -O (which then fully unrolls the loops of constant trip count), then count_spirv
// (spirv_cost.hpp). Runs the two tools in a temporary folder; GL-free.
#pragma once
#include "bench/spirv_cost.hpp"

#include <string>

namespace srefl::bench {

// "" when glslangValidator and spirv-opt are both on PATH, else one line naming what is missing
// (the bench prints it and leaves its cost columns out: no counts without the tools).
std::string spirv_tools_missing();

// Whether the loops are marked for unrolling before spirv-opt -O (the bench's counts), or kept
// as glslang wrote them (to measure what a loop's control costs when it stays a loop).
enum class Loops { unrolled, kept };

// The optimized SPIR-V of a complete GLSL shader (#version 450 first) of a stage glslang names
// ("frag", "vert", "comp"). Throws std::runtime_error with the tool's message when a tool is
// missing, fails or writes nothing.
std::vector<std::uint32_t> optimized_spirv(const std::string& glsl, const std::string& stage,
                                           Loops loops = Loops::unrolled);

// count_spirv(optimized_spirv(glsl, stage, loops)).
SpirvCost shader_cost(const std::string& glsl, const std::string& stage, Loops loops = Loops::unrolled);

}  // namespace srefl::bench
