#include "vk/spirv_dont_unroll.hpp"

#include "vk/offscreen_renderer.hpp"

namespace srefl::vk {

std::vector<uint32_t> spirv_dont_unroll(std::vector<uint32_t> spirv) {
    constexpr uint32_t kOpLoopMerge = 246;  // OpLoopMerge MergeBlock ContinueTarget LoopControl ...
    constexpr uint32_t kUnroll = 0x1, kDontUnroll = 0x2;
    constexpr size_t kHeaderWords = 5;  // magic, version, generator, bound, schema
    if (spirv.size() < kHeaderWords || spirv[0] != 0x07230203u) throw VkError("not a SPIR-V module");
    for (size_t i = kHeaderWords; i < spirv.size();) {
        const uint32_t words = spirv[i] >> 16, opcode = spirv[i] & 0xffffu;
        if (words == 0 || i + words > spirv.size()) throw VkError("a truncated SPIR-V module");
        if (opcode == kOpLoopMerge && words >= 4) spirv[i + 3] = (spirv[i + 3] & ~kUnroll) | kDontUnroll;
        i += words;
    }
    return spirv;
}

}  // namespace srefl::vk
