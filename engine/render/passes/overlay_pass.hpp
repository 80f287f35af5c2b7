// Render pass 3 when the overlay is shown: Dear ImGui's draw lists drawn over the post chain's
// result (so effects never blur the text), with the GL program "overlay" (shaders/overlay/),
// the font atlas as its texture, a vertex and an index buffer per frame in flight, and each
// draw command's clip rectangle as the scissor.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "render/descriptors.hpp"
#include "render/frame_ring.hpp"
#include "render/overlay_frame.hpp"
#include "render/programs/gpu_program.hpp"
#include "render/programs/uniforms.hpp"
#include "render/targets.hpp"
#include "render/uniform_ring.hpp"
#include "vk/commands.hpp"
#include "vk/memory.hpp"

struct ImDrawData;

namespace crystals {

class OverlayPass {
  public:
    OverlayPass(const vk::Device& device, ProgramBinary program, const OverlayAtlas& atlas,
                vk::CommandPool& uploads, DescriptorPool& pool, const UniformRing& ring,
                uint32_t framesInFlight);

    // (Re)creates the framebuffers of the images the post chain may end in; device idle.
    void bindTargets(const RenderTargets& targets);
    // Copies `frame`'s atlas updates, then draws its lists over `image` (one of the targets,
    // in SHADER_READ_ONLY_OPTIMAL layout, left so), with slot `slot`'s buffers: the GPU must be
    // done with that slot's previous frame.
    void record(VkCommandBuffer cmd, uint32_t slot, UniformRing& ring, const vk::Image& image,
                VkExtent2D extent, const OverlayFrame& frame);

  private:
    struct Geometry {
        vk::Buffer vertices, indices, atlasTexels;
    };
    void upload(Geometry& g, const ImDrawData& data);
    void updateAtlas(VkCommandBuffer cmd, Geometry& g,
                     const std::vector<OverlayAtlasUpdate>& updates);

    const vk::Device* device_;
    vk::UniqueRenderPass renderPass_;
    GpuProgram program_;
    vk::UniquePipeline pipeline_;
    vk::Image atlas_;
    VkExtent2D atlasExtent_;
    vk::UniqueSampler sampler_;
    DescriptorSet set_;
    UniformBlock uniforms_;
    std::vector<Geometry> geometry_;  // one per frame in flight
    struct Target {
        VkImage image;
        vk::UniqueFramebuffer framebuffer;
    };
    // Each frame slot's scene colour and two ping-pong images.
    std::array<Target, 3 * kFramesInFlight> targets_{};
};

}  // namespace crystals
