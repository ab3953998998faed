// SPIR-V with every loop marked DontUnroll (OpLoopMerge's Loop Control: the Unroll bit cleared,
// DontUnroll set): the same program, a hint to the driver's compiler. The offscreen Vulkan client
// applies it on lavapipe, whose compiler (Mesa 22.3.6, Debian 12) crashes its queue thread on the
// floor shader's unrolled sub-sample loops (offscreen_renderer.cpp says where).
#pragma once
#include <cstdint>
#include <vector>

namespace srefl::vk {

// Throws VkError on a truncated module (an instruction's word count past the end, or 0).
std::vector<uint32_t> spirv_dont_unroll(std::vector<uint32_t> spirv);

}  // namespace srefl::vk
