// GLSL to SPIR-V for the Vulkan clients (the offscreen renderer's tests, aco_stats): glslangValidator
// -V (Debian's glslang-tools), run on a temporary file. Throws std::runtime_error with glslang's
// messages when the text does not compile, and NoGlslang when the tool is missing.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace srefl::vk {

struct NoGlslang : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// stage: "vert" or "frag".
std::vector<uint32_t> compile_spirv(const std::string& glsl, const char* stage);

}  // namespace srefl::vk
