// What a pipeline layout and its colour attachments need to know of a SPIR-V module: the
// descriptors it declares (set, binding, kind) and, for a fragment shader, the components of each
// output location. Read from the module's decorations and types, as spirv-reflect would, for the
// few kinds the project's shaders use; GL-free, no Vulkan needed.
#pragma once
#include <cstdint>
#include <vector>

namespace srefl::vk {

enum class DescriptorKind { uniform_buffer, storage_buffer, combined_image_sampler, sampled_image, storage_image, sampler };

struct Descriptor {
    std::uint32_t set = 0, binding = 0;
    DescriptorKind kind = DescriptorKind::uniform_buffer;
    bool operator==(const Descriptor& o) const { return set == o.set && binding == o.binding && kind == o.kind; }
};

struct SpirvInterface {
    std::vector<Descriptor> descriptors;       // every variable with a Binding decoration
    std::vector<int> output_components;        // by Location: 1 to 4, 0 where none is declared
};

// Throws std::invalid_argument when the words are not a well-formed module.
SpirvInterface spirv_interface(const std::vector<std::uint32_t>& words);

}  // namespace srefl::vk
