// An offscreen Vulkan client (issue 14): no window, no surface. It draws one full-screen triangle
// with a vertex and a fragment shader (SPIR-V) into a float image and reads the image back; the
// fragment shader's uniform blocks (set 0) are filled with given bytes, per binding. The project
// fills them with pack_floor_blocks' bytes, the very ones the OpenGL host uploads (one source of
// truth: draw/pack_blocks.hpp). Runs on any Vulkan 1.0 device; here Mesa's lavapipe (llvmpipe).
#pragma once
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace srefl::vk {

// A Vulkan call that failed: the call and its VkResult.
struct VkError : std::runtime_error {
    using std::runtime_error::runtime_error;
};
// No Vulkan instance or no device with a graphics queue: the client cannot start.
struct NoVulkanDevice : VkError {
    using VkError::VkError;
};

struct UniformBytes {
    int binding;                       // layout(binding = N) in set 0
    std::vector<unsigned char> bytes;  // std140, as the shader declares the block
};

class OffscreenRenderer {
public:
    // The first physical device with a graphics queue (VK_ICD_FILENAMES picks a driver).
    // Throws NoVulkanDevice when there is none.
    OffscreenRenderer();
    ~OffscreenRenderer();
    OffscreenRenderer(const OffscreenRenderer&) = delete;
    OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

    std::string device_name() const;

    // One draw of vertices 0, 1, 2 into a width x height R32G32B32A32_SFLOAT image cleared to 0;
    // returns its texels, RGBA, row y = 0 (gl_FragCoord.y = 0.5) first. Every binding the
    // fragment shader declares must be in `blocks`. Throws VkError.
    std::vector<float> draw(const std::vector<uint32_t>& vertex_spirv, const std::vector<uint32_t>& fragment_spirv,
                            const std::vector<UniformBytes>& blocks, int width, int height);

private:
    struct Device;
    std::unique_ptr<Device> device_;
};

}  // namespace srefl::vk
