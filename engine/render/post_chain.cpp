#include "render/post_chain.hpp"

#include "render/gl_conventions.hpp"
#include "vk/check.hpp"
#include "vk/pipeline.hpp"

namespace crystals {
namespace {

vk::UniqueRenderPass createPostPass(const vk::Device& device) {
    // The full-screen triangle covers every pixel: the old contents are never loaded.
    VkAttachmentDescription attachment{0,
                                       kColorFormat,
                                       VK_SAMPLE_COUNT_1_BIT,
                                       VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                       VK_ATTACHMENT_STORE_OP_STORE,
                                       VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                       VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                       VK_IMAGE_LAYOUT_UNDEFINED,
                                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkAttachmentReference color{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &color;
    VkSubpassDependency dependencies[2]{};
    // Earlier reads (the previous effect or frame, the readback) and writes of this image end
    // before it is written; the input written by the pass before is visible to our sampling.
    dependencies[0] = {
        VK_SUBPASS_EXTERNAL,
        0,
        VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT |
            VK_PIPELINE_STAGE_TRANSFER_BIT,
        VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
        VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
        VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_SHADER_READ_BIT,
        0};
    dependencies[1] = {0,
                       VK_SUBPASS_EXTERNAL,
                       VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                       VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT,
                       0};
    VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    info.attachmentCount = 1;
    info.pAttachments = &attachment;
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    info.dependencyCount = 2;
    info.pDependencies = dependencies;
    VkRenderPass pass;
    VK_CHECK(vkCreateRenderPass(device, &info, nullptr, &pass));
    return vk::UniqueRenderPass(device, pass);
}

vk::UniqueSampler createScreenSampler(const vk::Device& device) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = VK_FILTER_LINEAR;
    info.minFilter = VK_FILTER_LINEAR;
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.addressModeU = info.addressModeV = info.addressModeW =
        VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VkSampler sampler;
    VK_CHECK(vkCreateSampler(device, &info, nullptr, &sampler));
    return vk::UniqueSampler(device, sampler);
}

}  // namespace

PostChain::PostChain(const vk::Device& device, const AssetSource& assets,
                     const std::vector<std::string>& effects, DescriptorPool& pool)
    : device_(&device), renderPass_(createPostPass(device)), sampler_(createScreenSampler(device)) {
    for (const auto& name : effects) {
        auto program = std::make_unique<GpuProgram>(device, loadProgram(assets, name));
        vk::PipelineDesc desc;
        desc.vertex = program->vertex();
        desc.fragment = program->fragment();
        desc.layout = program->layout();
        desc.renderPass = renderPass_;
        desc.frontFace = gl::kFrontFace;
        vk::UniquePipeline pipeline = vk::createGraphicsPipeline(device, desc);
        VkDescriptorSet set = pool.allocate(program->setLayout());
        UniformBlock uniforms(program->reflection(), program->name());
        effects_.push_back({std::move(program), std::move(pipeline), set, std::move(uniforms)});
    }
}

void PostChain::bindTargets(const RenderTargets& targets, const UniformRing& ring) {
    for (size_t i = 0; i < 2; ++i) {
        VkImageView view = targets.post[i].view;
        VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        info.renderPass = renderPass_;
        info.attachmentCount = 1;
        info.pAttachments = &view;
        info.width = targets.extent.width;
        info.height = targets.extent.height;
        info.layers = 1;
        VkFramebuffer framebuffer;
        VK_CHECK(vkCreateFramebuffer(*device_, &info, nullptr, &framebuffer));
        framebuffers_[i] = vk::UniqueFramebuffer(*device_, framebuffer);
    }
    for (size_t i = 0; i < effects_.size(); ++i) {
        const vk::Image& input = i == 0 ? targets.scene : targets.post[(i - 1) % 2];
        const SamplerBinding samplers[] = {{"screenTexture", input.view, sampler_}};
        writeProgramSet(*device_, effects_[i].set, *effects_[i].program, ring.buffer(), samplers);
    }
}

const vk::Image& PostChain::record(VkCommandBuffer cmd, UniformRing& ring,
                                   const RenderTargets& targets, const FrameState& state) {
    const VkExtent2D extent = targets.extent;
    const VkViewport viewport = gl::viewport(extent);
    const VkRect2D scissor{{0, 0}, extent};
    for (size_t i = 0; i < effects_.size(); ++i) {
        Effect& effect = effects_[i];
        VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
        begin.renderPass = renderPass_;
        begin.framebuffer = framebuffers_[i % 2];
        begin.renderArea = scissor;
        vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, effect.pipeline);
        // The uniforms every effect may declare, filled by name when it does.
        effect.uniforms.set("resolution", glm::vec2(extent.width, extent.height));
        effect.uniforms.set("time", static_cast<float>(state.time));
        effect.uniforms.set("frame", static_cast<int>(state.frame));
        effect.uniforms.set("mouse", state.mouse);
        uint32_t offset = ring.push(effect.uniforms.bytes());
        const uint32_t offsets = effect.program->reflection().uniformBlockSize ? 1 : 0;
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, effect.program->layout(), 0,
                                1, &effect.set, offsets, &offset);
        vkCmdDraw(cmd, 3, 1, 0, 0);
        vkCmdEndRenderPass(cmd);
    }
    return effects_.empty() ? targets.scene : targets.post[(effects_.size() - 1) % 2];
}

}  // namespace crystals
