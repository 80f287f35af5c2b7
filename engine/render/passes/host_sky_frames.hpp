// The sky of a CPU device's frames, drawn by the host (render/host_sky) in place of the sky's
// draw: straight into the frame slot's scene colour, a linear image in the host's memory (in
// the GENERAL layout, where Renderer::endFrame left it), over which the scene pass then draws
// the crystals (ScenePass::Use::OverHostSky). The sky cache's choices (render/passes/sky_cache)
// hold as on the device: a sky that stays is drawn once into a buffer of the host's, which each
// frame copies into its scene colour (ScenePass::Use::OverCachedSky): on lavapipe a memory copy
// on its queue thread, which the rasterizer threads overlap better than a copy by ours.
#pragma once

#include <cstdint>
#include <vector>

#include "core/band_workers.hpp"
#include "render/frame_ring.hpp"
#include "render/host_sky.hpp"
#include "render/passes/scene_pass.hpp"
#include "render/passes/sky_cache.hpp"
#include "render/targets.hpp"
#include "vk/memory.hpp"

namespace crystals {

class HostSkyFrames {
  public:
    explicit HostSkyFrames(const vk::Device& device);
    // The sky of `view` into slot `slot`'s scene colour (desc.hostRead, rows unpadded), drawn
    // or copied from the cache as `use` says; returns the scene pass's variant that follows.
    ScenePass::Use record(VkCommandBuffer cmd, SkyCache::Use use, const RenderTargets& targets,
                          uint32_t slot, const std::vector<CubeLevel>& levels,
                          const HostSkyView& view);

  private:
    void drawInto(uint8_t* pixels, const std::vector<CubeLevel>& levels, const HostSkyView& view);

    const vk::Device* device_;
    // The sky Use::Build drew. Built only when the frame before did not read it (a key comes
    // twice first): with two frames in flight, none that reads it is in flight then.
    vk::Buffer cache_;
    BandWorkers workers_;  // the sky's rows in bands, one a core (up to four)
};
static_assert(kFramesInFlight == 2, "HostSkyFrames::cache_ would need a wait before Build");

}  // namespace crystals
