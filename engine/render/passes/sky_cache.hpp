// The sky kept between frames. Its pixels depend on nothing but its program and its uniforms
// (the camera's rotation and projection, the level of detail): the sky is seen from the eye's
// rotation alone, so they stay the same while the camera stands or only moves, the crystals
// turning or not. While they do, the sky drawn once into targets.sky is copied into each
// frame's scene colour and only the crystals are drawn over it, a copy of the image in place
// of a filtered cube-map sample per pixel. Single-sample only (ScenePass::cachesSky).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "render/targets.hpp"

namespace crystals {

class SkyCache {
  public:
    enum class Use {
        Draw,   // drawn with the crystals, as without a cache
        Build,  // drawn alone into the cache, then reused in this frame
        Reuse,  // the cache holds this sky
    };
    // What the frame whose sky is `key` (SceneDraws::skyKey) does. The cache is built only
    // when a key comes twice in a row, so that a camera turning every frame never pays for
    // the copy.
    Use next(std::span<const std::byte> key);
    // The targets were made again: the cached image is gone.
    void invalidate();

  private:
    std::vector<std::byte> cached_, previous_;
    bool valid_ = false;
};

// Records the barrier before a sky's copy into frame slot `slot`'s scene colour (the cached
// sky's, or the host's: render/passes/host_sky_frames): the slot's earlier reads and writes of
// it first. Leaves it TRANSFER_DST_OPTIMAL, its contents to be replaced.
void prepareSceneForSkyCopy(VkCommandBuffer cmd, const RenderTargets& targets, uint32_t slot);

// Records the copy of targets.sky (left TRANSFER_SRC_OPTIMAL by the sky's pass) into frame slot
// `slot`'s scene colour, left TRANSFER_DST_OPTIMAL for ScenePass::Use::OverCachedSky.
void copyCachedSky(VkCommandBuffer cmd, const RenderTargets& targets, uint32_t slot);

}  // namespace crystals
