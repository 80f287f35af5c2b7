#include "render/passes/scene_pass.hpp"

#include <vector>

#include "core/error.hpp"
#include "render/gl_conventions.hpp"
#include "vk/check.hpp"
#include "vk/render_pass.hpp"

namespace crystals {

namespace {

VkAttachmentDescription2 description2(const VkAttachmentDescription& a) {
    VkAttachmentDescription2 d{VK_STRUCTURE_TYPE_ATTACHMENT_DESCRIPTION_2};
    d.flags = a.flags;
    d.format = a.format;
    d.samples = a.samples;
    d.loadOp = a.loadOp;
    d.storeOp = a.storeOp;
    d.stencilLoadOp = a.stencilLoadOp;
    d.stencilStoreOp = a.stencilStoreOp;
    d.initialLayout = a.initialLayout;
    d.finalLayout = a.finalLayout;
    return d;
}

VkAttachmentReference2 reference2(uint32_t attachment, VkImageLayout layout,
                                  VkImageAspectFlags aspect) {
    VkAttachmentReference2 r{VK_STRUCTURE_TYPE_ATTACHMENT_REFERENCE_2};
    r.attachment = attachment;
    r.layout = layout;
    r.aspectMask = aspect;
    return r;
}

VkSubpassDependency2 dependency2(const VkSubpassDependency& d) {
    VkSubpassDependency2 out{VK_STRUCTURE_TYPE_SUBPASS_DEPENDENCY_2};
    out.srcSubpass = d.srcSubpass;
    out.dstSubpass = d.dstSubpass;
    out.srcStageMask = d.srcStageMask;
    out.dstStageMask = d.dstStageMask;
    out.srcAccessMask = d.srcAccessMask;
    out.dstAccessMask = d.dstAccessMask;
    out.dependencyFlags = d.dependencyFlags;
    return out;
}

// The MSAA pass that also resolves its depth (VK_KHR_depth_stencil_resolve, sample 0) into
// attachment 3, kept for depthTexture: the same attachments and dependencies as the
// VkRenderPassCreateInfo pass, through vkCreateRenderPass2KHR.
VkRenderPass createDepthResolvingPass(const vk::Device& device,
                                      std::vector<VkAttachmentDescription> attachments,
                                      const VkSubpassDependency (&dependencies)[2]) {
    // The multisampled depth is then only needed inside the pass.
    attachments[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachments[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    VkAttachmentDescription resolved = attachments[1];
    resolved.samples = VK_SAMPLE_COUNT_1_BIT;
    resolved.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    resolved.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    resolved.finalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    attachments.push_back(resolved);
    std::vector<VkAttachmentDescription2> descriptions;
    for (const auto& a : attachments) descriptions.push_back(description2(a));

    const VkAttachmentReference2 color =
        reference2(0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_ASPECT_COLOR_BIT);
    const VkAttachmentReference2 depth =
        reference2(1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_IMAGE_ASPECT_DEPTH_BIT);
    const VkAttachmentReference2 resolve =
        reference2(2, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_ASPECT_COLOR_BIT);
    const VkAttachmentReference2 depthResolve =
        reference2(3, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_IMAGE_ASPECT_DEPTH_BIT);
    VkSubpassDescriptionDepthStencilResolve depthResolveInfo{
        VK_STRUCTURE_TYPE_SUBPASS_DESCRIPTION_DEPTH_STENCIL_RESOLVE};
    depthResolveInfo.depthResolveMode = VK_RESOLVE_MODE_SAMPLE_ZERO_BIT;  // always supported
    depthResolveInfo.stencilResolveMode = VK_RESOLVE_MODE_NONE;
    depthResolveInfo.pDepthStencilResolveAttachment = &depthResolve;
    VkSubpassDescription2 subpass{VK_STRUCTURE_TYPE_SUBPASS_DESCRIPTION_2};
    subpass.pNext = &depthResolveInfo;
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &color;
    subpass.pResolveAttachments = &resolve;
    subpass.pDepthStencilAttachment = &depth;

    // Resolves write in the colour-output stage: the outgoing dependency covers it too.
    VkSubpassDependency2 deps[2] = {dependency2(dependencies[0]), dependency2(dependencies[1])};
    deps[0].dstStageMask |= VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    deps[1].srcAccessMask |= VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;

    VkRenderPassCreateInfo2 info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO_2};
    info.attachmentCount = static_cast<uint32_t>(descriptions.size());
    info.pAttachments = descriptions.data();
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    info.dependencyCount = 2;
    info.pDependencies = deps;
    VkRenderPass pass;
    VK_CHECK(vkCreateRenderPass2KHR(device, &info, nullptr, &pass));
    return pass;
}

// The scene pass's attachments, in the order bindTargets gives their views.
std::vector<VkAttachmentDescription> sceneAttachments(VkFormat depthFormat,
                                                      VkSampleCountFlagBits samples,
                                                      bool keepDepth) {
    const bool msaa = samples != VK_SAMPLE_COUNT_1_BIT;
    std::vector<VkAttachmentDescription> attachments;
    // 0: colour, rendered to (multisampled, then discarded after the resolve, under MSAA).
    attachments.push_back({0, kColorFormat, samples, VK_ATTACHMENT_LOAD_OP_CLEAR,
                           msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE,
                           VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_DONT_CARE,
                           VK_IMAGE_LAYOUT_UNDEFINED,
                           msaa ? VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL
                                : VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
    // 1: depth, needed only within the pass, unless an effect samples it (depthTexture).
    attachments.push_back(
        {0, depthFormat, samples, VK_ATTACHMENT_LOAD_OP_CLEAR,
         keepDepth ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE,
         VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_DONT_CARE,
         VK_IMAGE_LAYOUT_UNDEFINED,
         keepDepth ? VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL
                   : VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL});
    // 2: the single-sample resolve target, under MSAA.
    if (msaa)
        attachments.push_back({0, kColorFormat, VK_SAMPLE_COUNT_1_BIT,
                               VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_STORE,
                               VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_DONT_CARE,
                               VK_IMAGE_LAYOUT_UNDEFINED,
                               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
    return attachments;
}

constexpr VkSubpassDependency kSceneDependencies[2] = {
    // The previous frame's reads of these images (post chain, readback) finish before we
    // write them again; the cached sky's copy into the colour (render/passes/sky_cache) before it
    // is loaded (the host's sky needs nothing: a submission makes the host's writes visible).
    // One set for every variant: compatible render passes have the same dependencies.
    {VK_SUBPASS_EXTERNAL, 0,
     VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT |
         VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
     VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT,
     VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
         VK_ACCESS_TRANSFER_WRITE_BIT,
     VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT |
         VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
     0},
    // The scene colour (and the kept depth) is then sampled by the post chain or copied out.
    {0, VK_SUBPASS_EXTERNAL,
     VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
     VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
     VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
     VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT, 0}};

}  // namespace

ScenePass::ScenePass(const vk::Device& device, VkFormat depthFormat, VkSampleCountFlagBits samples,
                     bool keepDepth)
    : device_(&device), samples_(samples) {
    const bool msaa = samples != VK_SAMPLE_COUNT_1_BIT;
    const std::vector<VkAttachmentDescription> attachments =
        sceneAttachments(depthFormat, samples, keepDepth);
    VkAttachmentReference color{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkAttachmentReference depth{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkAttachmentReference resolve{2, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &color;
    subpass.pResolveAttachments = msaa ? &resolve : nullptr;
    subpass.pDepthStencilAttachment = &depth;

    if (msaa && keepDepth) {
        if (!device.depthResolve())
            throw Error(std::string(device.properties().deviceName) +
                        " does not offer VK_KHR_depth_stencil_resolve: depthTexture cannot be "
                        "used with MSAA");
        resolveDepth_ = true;
        renderPass_ = vk::UniqueRenderPass(
            device, createDepthResolvingPass(device, attachments, kSceneDependencies));
        return;
    }

    renderPass_ = vk::createRenderPass(device, attachments, subpass, kSceneDependencies);
    if (msaa) return;

    // The sky alone into the cache: its colour is then copied out, every frame it is reused.
    std::vector<VkAttachmentDescription> skyOnly = attachments;
    skyOnly[0].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    skyOnly[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    skyOnly[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    skyOnly_ = vk::createRenderPass(device, skyOnly, subpass, kSceneDependencies);

    // The crystals over that copy: the colour is loaded, after the transfer that wrote it.
    std::vector<VkAttachmentDescription> over = attachments;
    over[0].loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    over[0].initialLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    overCachedSky_ = vk::createRenderPass(device, over, subpass, kSceneDependencies);

    // The crystals over the host's sky: written before the submission, in the GENERAL layout.
    over[0].initialLayout = VK_IMAGE_LAYOUT_GENERAL;
    overHostSky_ = vk::createRenderPass(device, over, subpass, kSceneDependencies);
}

void ScenePass::bindTargets(const RenderTargets& targets) {
    for (uint32_t slot = 0; slot < kFramesInFlight; ++slot) {
        const VkImageView scene = targets.frames[slot].scene.view;
        std::vector<VkImageView> views;
        if (resolveDepth_)
            views = {targets.sceneMsaa.view, targets.depth.view, scene, targets.depthResolved.view};
        else if (samples_ != VK_SAMPLE_COUNT_1_BIT)
            views = {targets.sceneMsaa.view, targets.depth.view, scene};
        else
            views = {scene, targets.depth.view};
        framebuffers_[slot] = vk::createFramebuffer(*device_, renderPass_, views, targets.extent);
    }
    skyFramebuffer_.reset();
    if (cachesSky() && targets.sky.view) {
        const VkImageView skyViews[] = {targets.sky.view, targets.depth.view};
        skyFramebuffer_ = vk::createFramebuffer(*device_, skyOnly_, skyViews, targets.extent);
    }
}

void ScenePass::begin(VkCommandBuffer cmd, VkExtent2D extent, uint32_t slot, Use use) const {
    VkClearValue clears[2]{};
    clears[0].color = {{0.0f, 0.0f, 0.0f, 1.0f}};
    clears[1].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    info.renderPass = use == Use::Whole           ? renderPass_.get()
                      : use == Use::SkyIntoCache  ? skyOnly_.get()
                      : use == Use::OverCachedSky ? overCachedSky_.get()
                                                  : overHostSky_.get();
    info.framebuffer =
        use == Use::SkyIntoCache ? skyFramebuffer_.get() : framebuffers_.at(slot).get();
    info.renderArea = {{0, 0}, extent};
    info.clearValueCount = 2;
    info.pClearValues = clears;
    vkCmdBeginRenderPass(cmd, &info, VK_SUBPASS_CONTENTS_INLINE);
    VkViewport viewport = gl::viewport(extent);
    VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

}  // namespace crystals
