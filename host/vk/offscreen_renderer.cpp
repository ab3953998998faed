#include "vk/offscreen_renderer.hpp"

#include "vk/pipeline_state.hpp"
#include "vk/spirv_dont_unroll.hpp"

#include <vulkan/vulkan.h>

#include <cstdlib>
#include <cstring>
#include <functional>

namespace srefl::vk {
namespace {

void check(VkResult r, const char* call) {
    if (r != VK_SUCCESS) throw VkError(std::string(call) + " failed (VkResult " + std::to_string(int(r)) + ")");
}
#define SREFL_VK(call) check(call, #call)

// Destroys what a draw made, newest first, whatever way the draw leaves (Magnum's owners, in one list).
class Cleanup {
public:
    ~Cleanup() {
        for (auto it = steps_.rbegin(); it != steps_.rend(); ++it) (*it)();
    }
    void add(std::function<void()> step) { steps_.push_back(std::move(step)); }

private:
    std::vector<std::function<void()>> steps_;
};

}  // namespace

struct OffscreenRenderer::Device {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t queue_family = 0;
    VkCommandPool pool = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties{};
    VkPhysicalDeviceMemoryProperties memory{};
    // lavapipe (Mesa 22.3.6) segfaults in its queue thread compiling the composed floor shader
    // once it unrolls the map pass's sub-sample loops: reduced, a 2 x 2 loop over
    // srefl_point_irradiance's I max(v.y, 0) inv_d^3 crashes, the same without max(), or not
    // unrolled (k = 1 or 32), does not; OpenGL on the same llvmpipe runs it. Marking the loops
    // DontUnroll (spirv_dont_unroll) avoids it; SREFL_VK_UNROLL=1 keeps the loops as compiled, to
    // see whether a newer Mesa still needs it.
    bool dont_unroll = false;

    ~Device() {
        if (pool) vkDestroyCommandPool(device, pool, nullptr);
        if (device) vkDestroyDevice(device, nullptr);
        if (instance) vkDestroyInstance(instance, nullptr);
    }

    uint32_t memory_type(uint32_t allowed, VkMemoryPropertyFlags want) const {
        for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
            if ((allowed & (1u << i)) && (memory.memoryTypes[i].propertyFlags & want) == want) return i;
        throw VkError("no Vulkan memory type with the properties needed");
    }

    // A buffer bound to fresh memory of the given properties.
    VkBuffer buffer(VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags props, VkDeviceMemory* mem,
                    Cleanup& cleanup) const {
        VkBufferCreateInfo info{};
        info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
        info.size = size;
        info.usage = usage;
        info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
        VkBuffer b;
        SREFL_VK(vkCreateBuffer(device, &info, nullptr, &b));
        cleanup.add([this, b] { vkDestroyBuffer(device, b, nullptr); });
        VkMemoryRequirements req;
        vkGetBufferMemoryRequirements(device, b, &req);
        VkMemoryAllocateInfo alloc{};
        alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
        alloc.allocationSize = req.size;
        alloc.memoryTypeIndex = memory_type(req.memoryTypeBits, props);
        SREFL_VK(vkAllocateMemory(device, &alloc, nullptr, mem));
        cleanup.add([this, m = *mem] { vkFreeMemory(device, m, nullptr); });
        SREFL_VK(vkBindBufferMemory(device, b, *mem, 0));
        return b;
    }

    VkShaderModule shader(const std::vector<uint32_t>& spirv, Cleanup& cleanup) const {
        VkShaderModuleCreateInfo info{};
        info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
        info.codeSize = spirv.size() * sizeof(uint32_t);
        info.pCode = spirv.data();
        VkShaderModule m;
        SREFL_VK(vkCreateShaderModule(device, &info, nullptr, &m));
        cleanup.add([this, m] { vkDestroyShaderModule(device, m, nullptr); });
        return m;
    }
};

OffscreenRenderer::OffscreenRenderer() : device_(std::make_unique<Device>()) {
    Device& d = *device_;
    VkApplicationInfo app{};
    app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
    app.pApplicationName = "srefl";
    app.apiVersion = VK_API_VERSION_1_0;
    VkInstanceCreateInfo instance_info{};
    instance_info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
    instance_info.pApplicationInfo = &app;
    if (VkResult r = vkCreateInstance(&instance_info, nullptr, &d.instance); r != VK_SUCCESS)
        throw NoVulkanDevice("no Vulkan instance (vkCreateInstance: VkResult " + std::to_string(int(r)) +
                             "; is a Vulkan driver installed, e.g. mesa-vulkan-drivers?)");
    uint32_t count = 0;
    vkEnumeratePhysicalDevices(d.instance, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    if (count) vkEnumeratePhysicalDevices(d.instance, &count, devices.data());
    for (VkPhysicalDevice p : devices) {
        uint32_t families = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(p, &families, nullptr);
        std::vector<VkQueueFamilyProperties> props(families);
        vkGetPhysicalDeviceQueueFamilyProperties(p, &families, props.data());
        for (uint32_t f = 0; f < families && !d.physical; ++f)
            if (props[f].queueFlags & VK_QUEUE_GRAPHICS_BIT) {
                d.physical = p;
                d.queue_family = f;
            }
        if (d.physical) break;
    }
    if (!d.physical) throw NoVulkanDevice("no Vulkan device with a graphics queue (" + std::to_string(count) + " devices)");
    vkGetPhysicalDeviceProperties(d.physical, &d.properties);
    vkGetPhysicalDeviceMemoryProperties(d.physical, &d.memory);
    const char* keep = std::getenv("SREFL_VK_UNROLL");
    d.dont_unroll = std::string(d.properties.deviceName).rfind("llvmpipe", 0) == 0 && !(keep && std::string(keep) == "1");

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue_info{};
    queue_info.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
    queue_info.queueFamilyIndex = d.queue_family;
    queue_info.queueCount = 1;
    queue_info.pQueuePriorities = &priority;
    VkDeviceCreateInfo device_info{};
    device_info.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
    device_info.queueCreateInfoCount = 1;
    device_info.pQueueCreateInfos = &queue_info;
    SREFL_VK(vkCreateDevice(d.physical, &device_info, nullptr, &d.device));
    vkGetDeviceQueue(d.device, d.queue_family, 0, &d.queue);
    VkCommandPoolCreateInfo pool_info{};
    pool_info.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
    pool_info.queueFamilyIndex = d.queue_family;
    SREFL_VK(vkCreateCommandPool(d.device, &pool_info, nullptr, &d.pool));
}

OffscreenRenderer::~OffscreenRenderer() = default;

std::string OffscreenRenderer::device_name() const { return device_->properties.deviceName; }

std::vector<float> OffscreenRenderer::draw(const std::vector<uint32_t>& vertex_spirv,
                                           const std::vector<uint32_t>& fragment_spirv,
                                           const std::vector<UniformBytes>& blocks, int width, int height) {
    const Device& d = *device_;
    VkDevice dev = d.device;
    Cleanup cleanup;
    const VkFormat format = VK_FORMAT_R32G32B32A32_SFLOAT;
    const VkExtent2D extent{uint32_t(width), uint32_t(height)};

    // The color image, its view, a render pass that leaves it ready to copy, a framebuffer.
    VkImageCreateInfo image_info{};
    image_info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
    image_info.imageType = VK_IMAGE_TYPE_2D;
    image_info.format = format;
    image_info.extent = {extent.width, extent.height, 1};
    image_info.mipLevels = 1;
    image_info.arrayLayers = 1;
    image_info.samples = VK_SAMPLE_COUNT_1_BIT;
    image_info.tiling = VK_IMAGE_TILING_OPTIMAL;
    image_info.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    image_info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage image;
    SREFL_VK(vkCreateImage(dev, &image_info, nullptr, &image));
    cleanup.add([=] { vkDestroyImage(dev, image, nullptr); });
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(dev, image, &req);
    VkMemoryAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = d.memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    VkDeviceMemory image_memory;
    SREFL_VK(vkAllocateMemory(dev, &alloc, nullptr, &image_memory));
    cleanup.add([=] { vkFreeMemory(dev, image_memory, nullptr); });
    SREFL_VK(vkBindImageMemory(dev, image, image_memory, 0));
    VkImageViewCreateInfo view_info{};
    view_info.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    view_info.image = image;
    view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view_info.format = format;
    view_info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view;
    SREFL_VK(vkCreateImageView(dev, &view_info, nullptr, &view));
    cleanup.add([=] { vkDestroyImageView(dev, view, nullptr); });

    VkAttachmentDescription attachment{};
    attachment.format = format;
    attachment.samples = VK_SAMPLE_COUNT_1_BIT;
    attachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachment.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachment.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachment.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    attachment.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    VkAttachmentReference color_ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &color_ref;
    // The copy after the pass waits for the attachment's writes.
    VkSubpassDependency after{};
    after.srcSubpass = 0;
    after.dstSubpass = VK_SUBPASS_EXTERNAL;
    after.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    after.dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
    after.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    after.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    VkRenderPassCreateInfo pass_info{};
    pass_info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
    pass_info.attachmentCount = 1;
    pass_info.pAttachments = &attachment;
    pass_info.subpassCount = 1;
    pass_info.pSubpasses = &subpass;
    pass_info.dependencyCount = 1;
    pass_info.pDependencies = &after;
    VkRenderPass pass;
    SREFL_VK(vkCreateRenderPass(dev, &pass_info, nullptr, &pass));
    cleanup.add([=] { vkDestroyRenderPass(dev, pass, nullptr); });
    VkFramebufferCreateInfo fb_info{};
    fb_info.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    fb_info.renderPass = pass;
    fb_info.attachmentCount = 1;
    fb_info.pAttachments = &view;
    fb_info.width = extent.width;
    fb_info.height = extent.height;
    fb_info.layers = 1;
    VkFramebuffer framebuffer;
    SREFL_VK(vkCreateFramebuffer(dev, &fb_info, nullptr, &framebuffer));
    cleanup.add([=] { vkDestroyFramebuffer(dev, framebuffer, nullptr); });

    // The uniform blocks: one host-visible buffer each, one descriptor set holding them all.
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (const UniformBytes& b : blocks)
        bindings.push_back({uint32_t(b.binding), VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr});
    VkDescriptorSetLayoutCreateInfo set_layout_info{};
    set_layout_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
    set_layout_info.bindingCount = uint32_t(bindings.size());
    set_layout_info.pBindings = bindings.data();
    VkDescriptorSetLayout set_layout;
    SREFL_VK(vkCreateDescriptorSetLayout(dev, &set_layout_info, nullptr, &set_layout));
    cleanup.add([=] { vkDestroyDescriptorSetLayout(dev, set_layout, nullptr); });
    VkPipelineLayoutCreateInfo layout_info{};
    layout_info.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
    layout_info.setLayoutCount = 1;
    layout_info.pSetLayouts = &set_layout;
    VkPipelineLayout layout;
    SREFL_VK(vkCreatePipelineLayout(dev, &layout_info, nullptr, &layout));
    cleanup.add([=] { vkDestroyPipelineLayout(dev, layout, nullptr); });

    VkDescriptorSet set = VK_NULL_HANDLE;
    if (!blocks.empty()) {
        VkDescriptorPoolSize pool_size{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uint32_t(blocks.size())};
        VkDescriptorPoolCreateInfo pool_info{};
        pool_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
        pool_info.maxSets = 1;
        pool_info.poolSizeCount = 1;
        pool_info.pPoolSizes = &pool_size;
        VkDescriptorPool pool;
        SREFL_VK(vkCreateDescriptorPool(dev, &pool_info, nullptr, &pool));
        cleanup.add([=] { vkDestroyDescriptorPool(dev, pool, nullptr); });
        VkDescriptorSetAllocateInfo set_info{};
        set_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
        set_info.descriptorPool = pool;
        set_info.descriptorSetCount = 1;
        set_info.pSetLayouts = &set_layout;
        SREFL_VK(vkAllocateDescriptorSets(dev, &set_info, &set));
        std::vector<VkDescriptorBufferInfo> infos(blocks.size());
        std::vector<VkWriteDescriptorSet> writes;
        for (size_t k = 0; k < blocks.size(); ++k) {
            const std::vector<unsigned char>& bytes = blocks[k].bytes;
            if (bytes.empty()) throw VkError("uniform block at binding " + std::to_string(blocks[k].binding) + " is empty");
            VkDeviceMemory mem;
            VkBuffer buf = d.buffer(bytes.size(), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                    VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, &mem, cleanup);
            void* p;
            SREFL_VK(vkMapMemory(dev, mem, 0, bytes.size(), 0, &p));
            std::memcpy(p, bytes.data(), bytes.size());
            vkUnmapMemory(dev, mem);
            infos[k] = {buf, 0, VkDeviceSize(bytes.size())};
            VkWriteDescriptorSet w{};
            w.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
            w.dstSet = set;
            w.dstBinding = uint32_t(blocks[k].binding);
            w.descriptorCount = 1;
            w.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
            w.pBufferInfo = &infos[k];
            writes.push_back(w);
        }
        vkUpdateDescriptorSets(dev, uint32_t(writes.size()), writes.data(), 0, nullptr);
    }

    // The pipeline: no vertex input, one triangle, the whole image as viewport.
    const VkShaderModule vertex_module = d.shader(d.dont_unroll ? spirv_dont_unroll(vertex_spirv) : vertex_spirv, cleanup);
    const VkShaderModule fragment_module = d.shader(d.dont_unroll ? spirv_dont_unroll(fragment_spirv) : fragment_spirv, cleanup);
    FullscreenPipeline state(vertex_module, fragment_module, extent, 1, layout);
    state.info.renderPass = pass;
    VkPipeline pipeline;
    SREFL_VK(vkCreateGraphicsPipelines(dev, VK_NULL_HANDLE, 1, &state.info, nullptr, &pipeline));
    cleanup.add([=] { vkDestroyPipeline(dev, pipeline, nullptr); });

    // Record: the pass, then the image into a host-visible buffer.
    const VkDeviceSize bytes = VkDeviceSize(width) * height * 4 * sizeof(float);
    VkDeviceMemory readback_memory;
    VkBuffer readback = d.buffer(bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                 VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                                 &readback_memory, cleanup);
    VkCommandBufferAllocateInfo cmd_info{};
    cmd_info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
    cmd_info.commandPool = d.pool;
    cmd_info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    cmd_info.commandBufferCount = 1;
    VkCommandBuffer cmd;
    SREFL_VK(vkAllocateCommandBuffers(dev, &cmd_info, &cmd));
    cleanup.add([=, pool = d.pool] { vkFreeCommandBuffers(dev, pool, 1, &cmd); });
    VkCommandBufferBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    SREFL_VK(vkBeginCommandBuffer(cmd, &begin));
    VkClearValue clear{};
    VkRenderPassBeginInfo pass_begin{};
    pass_begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    pass_begin.renderPass = pass;
    pass_begin.framebuffer = framebuffer;
    pass_begin.renderArea = state.scissor;
    pass_begin.clearValueCount = 1;
    pass_begin.pClearValues = &clear;
    vkCmdBeginRenderPass(cmd, &pass_begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    if (set) vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, nullptr);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRenderPass(cmd);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback, 1, &region);
    // The host reads the buffer after the fence: make the copy's writes visible to it.
    VkBufferMemoryBarrier to_host{};
    to_host.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER;
    to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    to_host.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    to_host.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    to_host.buffer = readback;
    to_host.size = VK_WHOLE_SIZE;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1, &to_host, 0,
                         nullptr);
    SREFL_VK(vkEndCommandBuffer(cmd));

    VkFenceCreateInfo fence_info{};

    fence_info.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    VkFence fence;
    SREFL_VK(vkCreateFence(dev, &fence_info, nullptr, &fence));
    cleanup.add([=] { vkDestroyFence(dev, fence, nullptr); });
    VkSubmitInfo submit{};
    submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    SREFL_VK(vkQueueSubmit(d.queue, 1, &submit, fence));
    SREFL_VK(vkWaitForFences(dev, 1, &fence, VK_TRUE, UINT64_MAX));

    std::vector<float> texels(size_t(width) * height * 4);
    void* p;
    SREFL_VK(vkMapMemory(dev, readback_memory, 0, bytes, 0, &p));
    std::memcpy(texels.data(), p, bytes);
    vkUnmapMemory(dev, readback_memory);
    return texels;
}

}  // namespace srefl::vk
