// The frames in flight, as vkguide's FrameData: kFramesInFlight slots (render/frame_slot.hpp,
// each with its command pool, buffer and fence) and the index of the slot the next frame
// takes, advanced in one place (submit). Every output stage (present/present_frames,
// render/offscreen_frames and so present/x11_frames and the headless run) draws through one; the
// renderer takes the Frame it hands out, whose slot picks the renderer's per-frame parts (its
// uniform ring's region, the overlay's geometry): the slot's fence guards them.
#pragma once

#include <cstdint>
#include <vector>

#include "render/frame_slot.hpp"

namespace crystals {

inline constexpr uint32_t kFramesInFlight = 2;

// The frame being recorded: its command buffer and its slot (< kFramesInFlight).
struct Frame {
    VkCommandBuffer cmd;
    uint32_t slot;
};

class FrameRing {
  public:
    explicit FrameRing(const vk::Device& device);
    // Waits for the frames still in flight.
    ~FrameRing();
    FrameRing(const FrameRing&) = delete;
    FrameRing& operator=(const FrameRing&) = delete;

    // The slot the next frame takes; what an output stage keeps per slot goes with it.
    uint32_t nextSlot() const { return next_; }
    // Waits for the next slot's previous frame, then begins recording in it.
    Frame begin();
    // Ends and submits the frame begun; the next frame takes the following slot. Returns the
    // slot submitted.
    uint32_t submit(const SubmitSemaphores& semaphores = {});
    // Waits until the GPU is done with `slot`'s last frame.
    void wait(uint32_t slot) const { slots_[slot].wait(); }

  private:
    const vk::Device* device_;
    std::vector<FrameSlot> slots_;  // kFramesInFlight
    uint32_t next_ = 0;
};

}  // namespace crystals
