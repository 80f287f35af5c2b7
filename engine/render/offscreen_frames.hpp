// The output stage of headless runs: frames in flight, each rendered and, when
// asked, its final image copied into host memory for the PNG writer. Rows come back
// bottom-up (GL order; see gl_conventions.hpp).
#pragma once

#include <span>
#include <vector>

#include "render/frame_slot.hpp"
#include "render/frame_state.hpp"
#include "render/renderer.hpp"
#include "vk/memory.hpp"

namespace crystals {

class OffscreenFrames {
  public:
    OffscreenFrames(const vk::Device& device, VkExtent2D extent);
    // Waits for the frames still in flight.
    ~OffscreenFrames();
    OffscreenFrames(const OffscreenFrames&) = delete;
    OffscreenFrames& operator=(const OffscreenFrames&) = delete;

    // Waits for the slot's previous frame, then records and submits this one.
    void submit(uint32_t slot, Renderer& renderer, const FrameState& state, bool readback);
    // Waits for the slot's frame; returns its pixels (valid until the slot is submitted again).
    std::span<const uint8_t> wait(uint32_t slot);

  private:
    struct Slot {
        FrameSlot frame;
        vk::Buffer pixels;
    };
    const vk::Device* device_;
    VkExtent2D extent_;
    std::vector<Slot> slots_;  // kFramesInFlight
};

}  // namespace crystals
