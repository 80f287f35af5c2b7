#include "window/x11_frames.hpp"

#include <algorithm>

namespace crystals {

X11Frames::X11Frames(const vk::Device& device, X11ImagePresenter& presenter, VkExtent2D extent)
    : device_(&device), presenter_(&presenter), extent_(extent) {
    frames_.emplace(device, extent);
}

void X11Frames::presentPending() {
    if (!pending_) return;
    presenter_->present(frames_->wait(*pending_), extent_.width, extent_.height);
    pending_.reset();
}

void X11Frames::draw(Renderer& renderer, const FrameState& state, Screenshot* shot) {
    const uint32_t slot = next_;
    next_ = (next_ + 1) % kFramesInFlight;
    frames_->submit(slot, renderer, state, true);
    presentPending();
    pending_ = slot;
    if (!shot) return;
    presentPending();
    const std::span<const uint8_t> pixels = frames_->wait(slot);
    shot->width = extent_.width;
    shot->height = extent_.height;
    shot->rgba.resize(pixels.size());
    const size_t rowBytes = size_t(extent_.width) * 4;
    for (uint32_t y = 0; y < extent_.height; ++y)  // bottom-up rows to top-down
        std::copy_n(pixels.data() + size_t(extent_.height - 1 - y) * rowBytes, rowBytes,
                    shot->rgba.data() + size_t(y) * rowBytes);
}

void X11Frames::resize(VkExtent2D extent) {
    presentPending();  // its pixels go with the slots
    frames_.reset();   // waits for the device
    extent_ = extent;
    frames_.emplace(*device_, extent);
}

}  // namespace crystals
