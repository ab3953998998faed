// The graphics pipeline state that the offscreen renderer and ACO's statistics (aco_stats.cpp)
// share: one full-screen triangle with no vertex input, filled, one sample, a viewport of
// width x height, every colour attachment written whole. Structs only: each caller creates the
// pipeline through its own entry points (aco_stats.cpp's from the loader it opens) and adds its
// own render pass or dynamic rendering. Holds pointers into itself: neither copied nor moved.
#pragma once
#include <vulkan/vulkan.h>

#include <vector>

namespace srefl::vk {

struct FullscreenPipeline {
    VkPipelineShaderStageCreateInfo stages[2]{};
    VkPipelineVertexInputStateCreateInfo vertex_input{};
    VkPipelineInputAssemblyStateCreateInfo assembly{};
    VkViewport viewport{};
    VkRect2D scissor{};
    VkPipelineViewportStateCreateInfo viewport_state{};
    VkPipelineRasterizationStateCreateInfo raster{};
    VkPipelineMultisampleStateCreateInfo multisample{};
    std::vector<VkPipelineColorBlendAttachmentState> blends;
    VkPipelineColorBlendStateCreateInfo blend{};
    VkGraphicsPipelineCreateInfo info{};

    FullscreenPipeline(VkShaderModule vertex, VkShaderModule fragment, VkExtent2D extent, size_t attachments,
                       VkPipelineLayout layout)
        : blends(attachments) {
        vertex_input.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
        assembly.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO;
        viewport_state.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO;
        raster.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO;
        multisample.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO;
        blend.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO;
        info.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
        for (int s = 0; s < 2; ++s) {
            stages[s].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
            stages[s].stage = s == 0 ? VK_SHADER_STAGE_VERTEX_BIT : VK_SHADER_STAGE_FRAGMENT_BIT;
            stages[s].module = s == 0 ? vertex : fragment;
            stages[s].pName = "main";
        }
        assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
        viewport = {0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
        scissor = {{0, 0}, extent};
        viewport_state.viewportCount = 1;
        viewport_state.pViewports = &viewport;
        viewport_state.scissorCount = 1;
        viewport_state.pScissors = &scissor;
        raster.polygonMode = VK_POLYGON_MODE_FILL;
        raster.cullMode = VK_CULL_MODE_NONE;
        raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
        raster.lineWidth = 1.0f;
        multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
        for (VkPipelineColorBlendAttachmentState& b : blends)
            b.colorWriteMask =
                VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
        blend.attachmentCount = uint32_t(blends.size());
        blend.pAttachments = blends.data();
        info.stageCount = 2;
        info.pStages = stages;
        info.pVertexInputState = &vertex_input;
        info.pInputAssemblyState = &assembly;
        info.pViewportState = &viewport_state;
        info.pRasterizationState = &raster;
        info.pMultisampleState = &multisample;
        info.pColorBlendState = &blend;
        info.layout = layout;
    }
    FullscreenPipeline(const FullscreenPipeline&) = delete;
    FullscreenPipeline& operator=(const FullscreenPipeline&) = delete;
};

}  // namespace srefl::vk
