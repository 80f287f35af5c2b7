// Graphics pipelines for the GL-dialect programs: the state each draw needs, spelled out once.
// Viewport and scissor are dynamic so that a resize rebuilds no pipeline.
#pragma once

#include <span>
#include <vector>

#include "vk/device.hpp"
#include "vk/handle.hpp"

namespace crystals::vk {

struct VertexAttribute {
    uint32_t location;
    VkFormat format;
    uint32_t offset;
};

struct PipelineDesc {
    VkShaderModule vertex;
    VkShaderModule fragment;
    VkPipelineLayout layout;
    VkRenderPass renderPass;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    uint32_t vertexStride = 0;  // 0: no vertex buffer (full-screen triangle)
    std::vector<VertexAttribute> attributes;
    bool depthTest = false;
    bool depthWrite = false;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
    VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
    // Straight alpha over what is there (the overlay's text and panels); off: replace.
    bool alphaBlend = false;
};

UniquePipeline createGraphicsPipeline(const Device& device, const PipelineDesc& desc);
UniqueShaderModule createShaderModule(const Device& device, std::span<const uint32_t> spirv);

}  // namespace crystals::vk
