// The sky of a CPU device's frames, drawn by the host (render/host_sky) in place of the sky's
// draw: straight into the frame slot's scene colour, a linear image in the host's memory (in
// the GENERAL layout, where Renderer::endFrame left it), over which the scene pass then draws
// the crystals (ScenePass::Use::OverHostSky). The sky cache's choices (render/passes/sky_cache)
// hold as on the device: a sky that stays is drawn once into the host's copy and copied from it.
#pragma once

#include <cstdint>
#include <vector>

#include "core/band_workers.hpp"
#include "render/host_sky.hpp"
#include "render/passes/sky_cache.hpp"
#include "vk/memory.hpp"

namespace crystals {

class HostSkyFrames {
  public:
    HostSkyFrames();
    // The sky of `view` into `scene` (desc.hostRead, rows unpadded), drawn or copied from the
    // cache as `use` says.
    void draw(SkyCache::Use use, const vk::Image& scene, const std::vector<CubeLevel>& levels,
              const HostSkyView& view);

  private:
    std::vector<uint8_t> cache_;  // the sky Use::Build drew
    BandWorkers workers_;         // the sky's rows in bands, one a core (up to four)
};

}  // namespace crystals
