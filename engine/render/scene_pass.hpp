// Render pass 1, the scene: crystals and skybox into colour and depth, multisampled and
// resolved when MSAA is on. The scene colour ends ready to be sampled by the post chain.
#pragma once

#include "render/targets.hpp"
#include "vk/handle.hpp"

namespace crystals {

class ScenePass {
  public:
    // `keepDepth`: the depth is stored and left SHADER_READ_ONLY for the post chain's
    // depthTexture; under MSAA it is resolved (sample 0) into a single-sample image, which
    // needs device.depthResolve().
    ScenePass(const vk::Device& device, VkFormat depthFormat, VkSampleCountFlagBits samples,
              bool keepDepth = false);
    VkRenderPass renderPass() const { return renderPass_; }
    VkSampleCountFlagBits samples() const { return samples_; }

    void bindTargets(const RenderTargets& targets);
    void begin(VkCommandBuffer cmd, VkExtent2D extent) const;

  private:
    const vk::Device* device_;
    VkSampleCountFlagBits samples_;
    bool resolveDepth_ = false;
    vk::UniqueRenderPass renderPass_;
    vk::UniqueFramebuffer framebuffer_;
};

}  // namespace crystals
