// Render pass 1, the scene: crystals and skybox into colour and depth, multisampled and
// resolved when MSAA is on. The scene colour ends ready to be sampled by the post chain.
// Without MSAA the pass has variants for the sky cache (render/passes/sky_cache): one that
// draws the sky alone into the cache image, one that draws the crystals over the cached sky; and
// one that draws them over the sky the host drew (render/passes/host_sky_frames).
#pragma once

#include <array>

#include "render/frame_ring.hpp"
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

    // Whether the sky cache's variants exist (single-sample only: a multisampled colour is
    // transient and cannot be copied into).
    bool cachesSky() const { return skyOnly_ != VK_NULL_HANDLE; }

    enum class Use {
        Whole,          // crystals and sky, the colour cleared
        SkyIntoCache,   // the sky alone into targets.sky, left for a transfer to read
        OverCachedSky,  // the crystals over the colour a transfer wrote (the cached sky)
        OverHostSky,  // the crystals over the colour the host wrote (render/passes/host_sky_frames)
    };
    void bindTargets(const RenderTargets& targets);
    // Into frame slot `slot`'s colour (RenderTargets::frames); the sky cache is shared.
    void begin(VkCommandBuffer cmd, VkExtent2D extent, uint32_t slot, Use use = Use::Whole) const;

  private:
    const vk::Device* device_;
    VkSampleCountFlagBits samples_;
    bool resolveDepth_ = false;
    vk::UniqueRenderPass renderPass_;
    // Compatible with renderPass_ (only load and store operations and layouts differ), so
    // that the same pipelines and framebuffers serve them.
    vk::UniqueRenderPass skyOnly_, overCachedSky_, overHostSky_;
    std::array<vk::UniqueFramebuffer, kFramesInFlight> framebuffers_;  // by frame slot
    vk::UniqueFramebuffer skyFramebuffer_;                             // targets.sky and the depth
};

}  // namespace crystals
