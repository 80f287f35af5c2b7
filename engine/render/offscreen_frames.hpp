// The output stage of headless runs: frames in flight (render/frame_ring.hpp), each rendered
// and, when asked, its final image copied into its slot's host buffer for the PNG writer. Rows
// come back bottom-up (GL order; see gl_conventions.hpp).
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
    // Waits for the slot's frame; returns its pixels (valid until the slot is submitted again).
    std::span<const uint8_t> wait(uint32_t slot);

  private:
    VkExtent2D extent_;
    std::vector<vk::Buffer> pixels_;  // per slot; before the ring, which waits for the frames
    FrameRing ring_;
};

}  // namespace crystals
