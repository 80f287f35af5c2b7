// The window's output stage: the swapchain and its frames, or X11 images
// (present/presentation_choice.hpp). Made for the framebuffer's size, waiting while the window
// starts minimised; recreated when that size changes or presentation reports it stale.
#pragma once

#include <optional>
#include <string>

#include "cli/options.hpp"
#include "present/present_frames.hpp"
#include "vk/swapchain.hpp"
#include "window/window.hpp"
#include "present/x11_frames.hpp"
#include "present/x11_image_present.hpp"

namespace crystals {

class Log;

class WindowOutput {
  public:
    WindowOutput(const Options& o, const vk::GpuInfo& gpu, const vk::Device& device,
                 const Surface& surface, const Window& window, const Log& log);
    WindowOutput(const WindowOutput&) = delete;
    WindowOutput& operator=(const WindowOutput&) = delete;

    // The size frames are drawn at; the renderer is made for it.
    VkExtent2D extent() const;
    // For the framebuffer's size now (the swapchain's frames, the renderer and the X11 frames
    // each wait for the frames in flight); `renderer` follows. Keeps the old output while the
    // window is minimised.
    void recreate(Renderer& renderer);
    PresentFrames::Status draw(Renderer& renderer, const FrameState& state, Screenshot* shot);
    // "present mode FIFO" or "X11 images".
    std::string describe() const;
    // Whether frames wait for the vertical blank: FIFO; never with X11 images.
    bool vsync() const;
    // Why vsync cannot be switched (X11 images, or a surface that offers only FIFO); empty
    // when it can.
    const std::string& vsyncLocked() const { return vsyncLocked_; }
    // The overlay's vsync box: the swapchain made again with the other present mode (waits
    // for the device to be idle). Only when vsyncLocked() is empty.
    void setVsync(bool on);

  private:
    const vk::Device* device_;
    const Window* window_;
    const Log* log_;
    const Surface* surface_;
    std::string vsyncLocked_;
    std::optional<vk::Swapchain> swapchain_;  // or, presenting X11 images:
    std::optional<X11ImagePresenter> x11_;
    void makeSwapchain(bool vsync);
    VkExtent2D x11Extent_{};
    // After what they present to: destroyed first (they wait for the device to be idle).
    std::optional<PresentFrames> frames_;  // swapchain
    std::optional<X11Frames> images_;      // X11 images
};

}  // namespace crystals
