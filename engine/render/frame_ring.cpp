#include "render/frame_ring.hpp"

namespace crystals {

FrameRing::FrameRing(const vk::Device& device) : device_(&device) {
    slots_.reserve(kFramesInFlight);
    for (uint32_t i = 0; i < kFramesInFlight; ++i) slots_.emplace_back(device);
}

FrameRing::~FrameRing() {
    waitIdleLogged(*device_);
}

Frame FrameRing::begin() {
    return {slots_[next_].begin(), next_};
}

uint32_t FrameRing::submit(const SubmitSemaphores& semaphores) {
    const uint32_t slot = next_;
    slots_[slot].submit(semaphores);
    next_ = (next_ + 1) % kFramesInFlight;
    return slot;
}

}  // namespace crystals
