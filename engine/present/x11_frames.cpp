#include "present/x11_frames.hpp"

namespace crystals {

X11Frames::X11Frames(const vk::Device& device, X11ImagePresenter& presenter, VkExtent2D extent)
    : device_(&device), presenter_(&presenter), extent_(extent) {
    frames_.emplace(device, extent);
}

void X11Frames::presentPending() {
    if (!pending_) return;
    presenter_->present(frames_->wait(pending_->slot), extent_.width, extent_.height);
    pending_.reset();
}

void X11Frames::draw(Renderer& renderer, const FrameState& state, Screenshot* shot) {
    if (pending_ && pending_->generation != renderer.imagesGeneration()) pending_.reset();
    const uint32_t slot = frames_->submit(renderer, state, true);
    presentPending();
    pending_ = Pending{slot, renderer.imagesGeneration()};
    if (!shot) return;
    presentPending();
    *shot = screenshotOf(frames_->wait(slot), extent_, true, false);  // the renderer's RGBA
}

void X11Frames::resize(VkExtent2D extent) {
    presentPending();  // its pixels go with the slots
    frames_.reset();   // waits for the device
    extent_ = extent;
    frames_.emplace(*device_, extent);
}

}  // namespace crystals
