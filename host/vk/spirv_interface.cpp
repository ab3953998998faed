#include "vk/spirv_interface.hpp"

#include <map>
#include <stdexcept>
#include <string>

namespace srefl::vk {
namespace {

// Opcodes, decorations and storage classes of the SPIR-V specification (sections 3.14, 3.20, 3.49).
enum Op : std::uint32_t {
    kTypeInt = 21, kTypeFloat = 22, kTypeVector = 23, kTypeImage = 25, kTypeSampler = 26, kTypeSampledImage = 27,
    kTypeArray = 28, kTypeRuntimeArray = 29, kTypePointer = 32, kVariable = 59, kDecorate = 71,
};
enum Decoration : std::uint32_t { kBufferBlock = 3, kLocation = 30, kBinding = 33, kDescriptorSet = 34 };
enum Storage : std::uint32_t { kUniformConstant = 0, kUniform = 2, kOutput = 3, kStorageBuffer = 12 };

struct Type {
    std::uint32_t op = 0;
    std::vector<std::uint32_t> operands;  // the words after the result id
};

}  // namespace

SpirvInterface spirv_interface(const std::vector<std::uint32_t>& w) {
    if (w.size() < 5 || w[0] != 0x07230203) throw std::invalid_argument("SPIR-V: no module header (magic 0x07230203)");
    std::map<std::uint32_t, Type> types;                               // by result id
    std::map<std::uint32_t, std::map<std::uint32_t, std::uint32_t>> decorations;  // id -> decoration -> literal
    std::vector<std::pair<std::uint32_t, std::uint32_t>> variables;    // (pointer type, id)
    for (std::size_t i = 5; i < w.size();) {
        const std::uint32_t count = w[i] >> 16, op = w[i] & 0xffff;
        if (count == 0 || i + count > w.size())
            throw std::invalid_argument("SPIR-V: instruction at word " + std::to_string(i) + " runs past the end");
        if (op == kDecorate && count >= 3) decorations[w[i + 1]][w[i + 2]] = count >= 4 ? w[i + 3] : 0;
        else if (op == kVariable && count >= 4) variables.emplace_back(w[i + 1], w[i + 2]);
        else if (op >= kTypeInt && op <= kTypePointer && count >= 2)
            types[w[i + 1]] = Type{op, std::vector<std::uint32_t>(w.begin() + long(i) + 2, w.begin() + long(i + count))};
        i += count;
    }
    auto type = [&](std::uint32_t id) -> const Type& {
        static const Type none;
        auto it = types.find(id);
        return it == types.end() ? none : it->second;
    };
    SpirvInterface out;
    for (auto [pointer_id, id] : variables) {
        const Type& pointer = type(pointer_id);
        if (pointer.op != kTypePointer || pointer.operands.size() < 2) continue;
        const std::uint32_t storage = pointer.operands[0];
        std::uint32_t pointee_id = pointer.operands[1];
        // An array of descriptors counts as its element's kind.
        while (type(pointee_id).op == kTypeArray || type(pointee_id).op == kTypeRuntimeArray)
            pointee_id = type(pointee_id).operands.at(0);
        const Type& pointee = type(pointee_id);
        const auto& d = decorations[id];
        if (d.count(kBinding)) {
            Descriptor desc;
            desc.binding = d.at(kBinding);
            desc.set = d.count(kDescriptorSet) ? d.at(kDescriptorSet) : 0;
            if (storage == kStorageBuffer || (storage == kUniform && decorations[pointee_id].count(kBufferBlock)))
                desc.kind = DescriptorKind::storage_buffer;
            else if (storage == kUniform)
                desc.kind = DescriptorKind::uniform_buffer;
            else if (storage == kUniformConstant && pointee.op == kTypeSampledImage)
                desc.kind = DescriptorKind::combined_image_sampler;
            else if (storage == kUniformConstant && pointee.op == kTypeSampler)
                desc.kind = DescriptorKind::sampler;
            else if (storage == kUniformConstant && pointee.op == kTypeImage && pointee.operands.size() >= 6)
                desc.kind = pointee.operands[5] == 2 ? DescriptorKind::storage_image : DescriptorKind::sampled_image;
            else
                continue;
            out.descriptors.push_back(desc);
        } else if (storage == kOutput && d.count(kLocation)) {
            const std::uint32_t location = d.at(kLocation);
            const int components = pointee.op == kTypeVector ? int(pointee.operands.at(1)) : 1;
            if (out.output_components.size() <= location) out.output_components.resize(location + 1, 0);
            out.output_components[location] = components;
        }
    }
    return out;
}

}  // namespace srefl::vk
