// Render pass 2, post-processing: a chain of full-screen passes, each sampling the previous
// output (the scene colour first) into one of two ping-pong images. The chain is data: one
// entry per effect, run in order in a loop.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "render/descriptors.hpp"
#include "render/frame_state.hpp"
#include "render/program.hpp"
#include "render/targets.hpp"
#include "render/uniform_ring.hpp"
#include "render/uniforms.hpp"

namespace crystals {

class PostChain {
  public:
    PostChain(const vk::Device& device, const AssetSource& assets,
              const std::vector<std::string>& effects, DescriptorPool& pool);

    // (Re)creates framebuffers and input bindings for new targets; the device must be idle.
    void bindTargets(const RenderTargets& targets, const UniformRing& ring);
    // Records every effect; returns the image holding the result (SHADER_READ_ONLY layout).
    const vk::Image& record(VkCommandBuffer cmd, UniformRing& ring, const RenderTargets& targets,
                            const FrameState& state);
    size_t size() const { return effects_.size(); }

  private:
    struct Effect {
        std::unique_ptr<GpuProgram> program;
        vk::UniquePipeline pipeline;
        VkDescriptorSet set;
        UniformBlock uniforms;
    };

    const vk::Device* device_;
    vk::UniqueRenderPass renderPass_;
    vk::UniqueSampler sampler_;
    std::vector<Effect> effects_;
    std::array<vk::UniqueFramebuffer, 2> framebuffers_;
};

}  // namespace crystals
