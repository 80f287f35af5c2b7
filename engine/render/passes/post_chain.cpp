#include "render/passes/post_chain.hpp"

#include <algorithm>

#include "render/gl_conventions.hpp"
#include "render/passes/color_pass.hpp"
#include "vk/check.hpp"
#include "vk/pipeline.hpp"
#include "vk/sampler.hpp"

namespace crystals {
namespace {

vk::UniqueRenderPass createPostPass(const vk::Device& device) {
    // The full-screen triangle covers every pixel: the old contents are never loaded. Earlier
    // reads (the previous effect or frame, the readback) and writes of this image end before it
    // is written; the input written by the pass before is visible to our sampling.
    const VkSubpassDependency entry{
        VK_SUBPASS_EXTERNAL,
        0,
        VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT |
            VK_PIPELINE_STAGE_TRANSFER_BIT,
        VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
        VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
        VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_SHADER_READ_BIT,
        0};
    return createColorPass(device, VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_IMAGE_LAYOUT_UNDEFINED,
                           entry);
}

}  // namespace

PostChain::PostChain(const vk::Device& device, std::vector<ChainEffect> effects,
                     DescriptorPool& pool, vk::CommandPool& uploads)
    : device_(&device),
      pool_(&pool),
      uploads_(&uploads),
      renderPass_(createPostPass(device)),
      sampler_(
          vk::createClampedSampler(device, VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST, 0.0f)),
      // Depth formats need not support linear filtering: read the nearest texel.
      depthSampler_(vk::createClampedSampler(device, VK_FILTER_NEAREST,
                                             VK_SAMPLER_MIPMAP_MODE_NEAREST, 0.0f)) {
    for (ChainEffect& effect : effects) effects_.push_back(makeEffect(std::move(effect)));
}

PostChain::Effect PostChain::makeEffect(ChainEffect entry) {
    auto program = std::make_unique<GpuProgram>(*device_, std::move(entry.program));
    vk::PipelineDesc desc;
    desc.vertex = program->vertex();
    desc.fragment = program->fragment();
    desc.layout = program->layout();
    desc.renderPass = renderPass_;
    desc.frontFace = gl::kFrontFace;
    vk::UniquePipeline pipeline = vk::createGraphicsPipeline(*device_, desc);
    std::array<DescriptorSet, kFramesInFlight> sets;
    for (DescriptorSet& set : sets) set = pool_->allocate(program->setLayout());
    UniformBlock uniforms(program->reflection(), program->name());
    std::vector<OwnUniform> own = ownUniformsOf(program->reflection());
    Effect effect{std::move(program), std::move(pipeline), std::move(sets), std::move(uniforms)};
    effect.own = std::move(own);
    effect.label = std::move(entry.label);
    effect.reloadKey = entry.reloadKey;
    return effect;
}

std::optional<size_t> PostChain::withReloadKey(int reloadKey) const {
    if (reloadKey < 0) return std::nullopt;
    const auto at = std::find_if(effects_.begin(), effects_.end(),
                                 [&](const Effect& e) { return e.reloadKey == reloadKey; });
    if (at == effects_.end()) return std::nullopt;
    return static_cast<size_t>(at - effects_.begin());
}

std::string PostChain::replaceProgram(size_t index, ProgramBinary program) {
    Effect& old = effects_.at(index);
    // Before any pipeline: a reload that would drop a --uniform value is refused.
    std::vector<OwnUniform> own = carryOver(old.own, program.reflection);
    const std::string unfilled = unfilledOf(program.reflection, own, &old.program->reflection());
    Effect effect = makeEffect({std::move(program), old.label, old.reloadKey});
    effect.enabled = old.enabled;
    effect.own = std::move(own);
    writeOwnUniforms(effect.own, effect.uniforms);
    old = std::move(effect);  // the old set goes back to the pool
    return unfilled;
}

std::string PostChain::unfilled(size_t index) const {
    const Effect& e = effects_.at(index);
    return unfilledOf(e.program->reflection(), e.own);
}

void PostChain::setUniforms(std::span<const UniformSetting> settings) {
    std::vector<EffectUniforms> effects;
    for (Effect& e : effects_) effects.push_back({&e.label, &e.program->reflection(), &e.own});
    applyUniformSettings(settings, effects);
    for (Effect& e : effects_) writeOwnUniforms(e.own, e.uniforms);
}

void PostChain::setOwnUniform(size_t index, size_t uniform, uint32_t component, float value) {
    Effect& effect = effects_.at(index);
    OwnUniform& u = effect.own.at(uniform);
    if (component >= u.components) return;
    u.value[component] = value;
    writeOwnUniforms({u}, effect.uniforms);
}

void PostChain::edit(const ChainEdit& edit, std::optional<ChainEffect> appended) {
    if (edit.kind == ChainEdit::Kind::Append)
        effects_.push_back(makeEffect(std::move(*appended)));
    else
        applyChainEdit(effects_, edit);  // a removed effect's set goes back to the pool
}

const vk::Image& PostChain::blackTexture(glsl::SamplerKind kind) {
    const bool cube = kind == glsl::SamplerKind::SamplerCube;
    vk::Image& image = black_[cube ? 1 : 0];
    if (image.image) return image;
    image = vk::createImage(*device_, {kColorFormat,
                                       {1, 1},
                                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                       VK_IMAGE_ASPECT_COLOR_BIT,
                                       VK_SAMPLE_COUNT_1_BIT,
                                       1,
                                       cube});
    uploads_->submitAndWait([&](VkCommandBuffer cmd) {
        vk::transitionImage(cmd, image.image, VK_IMAGE_ASPECT_COLOR_BIT,
                            vk::kUndefinedToTransferDst);
        const VkClearColorValue black{{0.0f, 0.0f, 0.0f, 1.0f}};
        const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0,
                                            VK_REMAINING_ARRAY_LAYERS};
        vkCmdClearColorImage(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1,
                             &range);
        vk::transitionImage(cmd, image.image, VK_IMAGE_ASPECT_COLOR_BIT,
                            vk::kTransferDstToShaderRead);
    });
    return image;
}

void PostChain::bindTargets(const RenderTargets& targets, const UniformRing& ring) {
    for (uint32_t slot = 0; slot < kFramesInFlight; ++slot) {
        const FrameColors& colors = targets.frames[slot];
        for (size_t i = 0; i < 2; ++i)
            framebuffers_[slot][i] =
                createColorFramebuffer(*device_, renderPass_, colors.post[i].view, targets.extent);
        // The k-th enabled effect reads the scene (k = 0) or the ping-pong image the one before
        // wrote.
        size_t k = 0;
        for (Effect& effect : effects_) {
            if (!effect.enabled) continue;
            const vk::Image& input = k == 0 ? colors.scene : colors.post[(k - 1) % 2];
            std::vector<SamplerBinding> samplers = {{"screenTexture", input.view, sampler_}};
            // The scene depth, kept only when some effect declared it at start-up (the renderer).
            if (targets.depthSampled)
                samplers.push_back({"depthTexture", targets.depthView(), depthSampler_});
            // Samplers the engine does not know read black (checkEffectInterface warned once).
            for (const glsl::Sampler& s : effect.program->reflection().samplers)
                if (s.name != "screenTexture" && s.name != "depthTexture")
                    samplers.push_back({s.name, blackTexture(s.kind).view, sampler_});
            writeProgramSet(*device_, effect.sets[slot], *effect.program, ring.buffer(), samplers);
            ++k;
        }
    }
}

const vk::Image& PostChain::record(VkCommandBuffer cmd, UniformRing& ring,
                                   const RenderTargets& targets, uint32_t slot,
                                   const FrameState& state) {
    const FrameColors& colors = targets.frames.at(slot);
    const VkExtent2D extent = targets.extent;
    const VkViewport viewport = gl::postViewport(extent);
    const VkRect2D scissor{{0, 0}, extent};
    size_t k = 0;  // enabled effects recorded so far
    for (Effect& effect : effects_) {
        if (!effect.enabled) continue;
        VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
        begin.renderPass = renderPass_;
        begin.framebuffer = framebuffers_[slot][k % 2];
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
        const VkDescriptorSet set = effect.sets[slot];
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, effect.program->layout(), 0,
                                1, &set, offsets, &offset);
        vkCmdDraw(cmd, 3, 1, 0, 0);
        vkCmdEndRenderPass(cmd);
        ++k;
    }
    return k == 0 ? colors.scene : colors.post[(k - 1) % 2];
}

}  // namespace crystals
