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
    // A frame pending from images the renderer has made again since (an MSAA switch) went with
    // them, where the frames are read in place: it is dropped.
    void draw(Renderer& renderer, const FrameState& state, Screenshot* shot);
    // A new size: the frame still pending is put at the old size, so call it before the
    // renderer's resize, whose images that frame may be read from.
    void resize(VkExtent2D extent);

  private:
    void presentPending();

    const vk::Device* device_;
    X11ImagePresenter* presenter_;
    VkExtent2D extent_;
    std::optional<OffscreenFrames> frames_;
    struct Pending {
        uint32_t slot;        // rendered but not yet put to the window
        uint64_t generation;  // of the renderer's images it was rendered into
    };
    std::optional<Pending> pending_;
};

}  // namespace crystals
