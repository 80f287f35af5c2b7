// The output stage of headless runs: frames in flight (render/frame_ring.hpp), each rendered
// and, when asked, its final image made readable by the host: read in place where the renderer's
// frame images are in the host's memory (a CPU device: render/targets.hpp), else copied into the
// slot's host buffer. Rows come back bottom-up (GL order; see gl_conventions.hpp).
#pragma once

#include <span>
#include <vector>

#include "render/frame_ring.hpp"
#include "render/frame_state.hpp"
#include "render/renderer.hpp"
#include "vk/memory.hpp"

namespace crystals {

class OffscreenFrames {
  public:
    OffscreenFrames(const vk::Device& device, VkExtent2D extent);
    OffscreenFrames(const OffscreenFrames&) = delete;
    OffscreenFrames& operator=(const OffscreenFrames&) = delete;

    // Waits for the next slot's previous frame, then records and submits this one; returns
    // the slot it took.
    uint32_t submit(Renderer& renderer, const FrameState& state, bool readback);
    // Waits for the slot's frame; returns its pixels, valid until the slot is submitted again
    // and, read in place, until the renderer makes its images again (Renderer::imagesGeneration).
    std::span<const uint8_t> wait(uint32_t slot);

  private:
    const vk::Device* device_;
    VkExtent2D extent_;
    // Per slot: the pixels of its last frame read back, in place or from its buffer (made the
    // first time the frame's image must be copied out).
    std::vector<std::span<const uint8_t>> pixels_;
    std::vector<vk::Buffer> buffers_;  // before the ring, which waits for the frames
    FrameRing ring_;
};

}  // namespace crystals
