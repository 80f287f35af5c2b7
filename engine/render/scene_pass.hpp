// Render pass 1, the scene: crystals and skybox into colour and depth, multisampled and
// resolved when MSAA is on. The scene colour ends ready to be sampled by the post chain.
#pragma once

#include "render/targets.hpp"
#include "vk/handle.hpp"

namespace crystals {

class ScenePass {
  public:
    ScenePass(const vk::Device& device, VkFormat depthFormat, VkSampleCountFlagBits samples);
    VkRenderPass renderPass() const { return renderPass_; }
    VkSampleCountFlagBits samples() const { return samples_; }

    void bindTargets(const RenderTargets& targets);
    void begin(VkCommandBuffer cmd, VkExtent2D extent) const;

  private:
    const vk::Device* device_;
    VkSampleCountFlagBits samples_;
    vk::UniqueRenderPass renderPass_;
    vk::UniqueFramebuffer framebuffer_;
};

}  // namespace crystals
