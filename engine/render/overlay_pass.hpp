// Render pass 3 when the overlay is shown: Dear ImGui's draw lists drawn over the post chain's
// result (so effects never blur the text), with the GL program "overlay" (shaders/overlay/),
// the font atlas as its texture, a vertex and an index buffer per frame in flight, and each
// draw command's clip rectangle as the scissor.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "render/descriptors.hpp"
#include "render/program.hpp"
#include "render/targets.hpp"
#include "render/uniform_ring.hpp"
#include "render/uniforms.hpp"
#include "vk/commands.hpp"
#include "vk/memory.hpp"

struct ImDrawData;

namespace crystals {

// The font atlas as ImGui rasterised it (GetTexDataAsRGBA32).
struct OverlayAtlas {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

class OverlayPass {
  public:
    OverlayPass(const vk::Device& device, ProgramBinary program, const OverlayAtlas& atlas,
                vk::CommandPool& uploads, DescriptorPool& pool, const UniformRing& ring,
                uint32_t framesInFlight);

    // (Re)creates the framebuffers of the images the post chain may end in; device idle.
    void bindTargets(const RenderTargets& targets);
    // Draws `data` over `image` (one of the targets, in SHADER_READ_ONLY_OPTIMAL layout, left
    // so), with slot `slot`'s buffers: the GPU must be done with that slot's previous frame.
    void record(VkCommandBuffer cmd, uint32_t slot, UniformRing& ring, const vk::Image& image,
                VkExtent2D extent, const ImDrawData& data);

  private:
    struct Geometry {
        vk::Buffer vertices, indices;
    };
    void upload(Geometry& g, const ImDrawData& data);

    const vk::Device* device_;
    vk::UniqueRenderPass renderPass_;
    GpuProgram program_;
    vk::UniquePipeline pipeline_;
    vk::Image atlas_;
    vk::UniqueSampler sampler_;
    DescriptorSet set_;
    UniformBlock uniforms_;
    std::vector<Geometry> geometry_;  // one per frame in flight
    struct Target {
        VkImage image;
        vk::UniqueFramebuffer framebuffer;
    };
    std::array<Target, 3> targets_{};  // the scene colour and the two ping-pong images
};

}  // namespace crystals
