// The window's output stage without a swapchain, for present/x11_image_present.hpp: two frames
// in flight, each rendered and read back (render/offscreen_frames.hpp); the frame before is put to
// the window while the next one renders, so readback, conversion and sending overlap rendering.
#pragma once

#include <optional>

#include "present/x11_image_present.hpp"
#include "render/offscreen_frames.hpp"
#include "render/screenshot_pixels.hpp"

namespace crystals {

class X11Frames {
  public:
    X11Frames(const vk::Device& device, X11ImagePresenter& presenter, VkExtent2D extent);

    // Renders this frame and puts the one before. With `shot`, puts this one too and fills
    // `shot` with the pixels put (not read back from the server: another window may cover it).
    void draw(Renderer& renderer, const FrameState& state, Screenshot* shot);
    // The renderer's new size (device idle); the frame still pending is put at the old size.
    void resize(VkExtent2D extent);

  private:
    void presentPending();

    const vk::Device* device_;
    X11ImagePresenter* presenter_;
    VkExtent2D extent_;
    std::optional<OffscreenFrames> frames_;
    std::optional<uint32_t> pending_;  // the slot rendered but not yet put to the window
};

}  // namespace crystals
