// The window's output stage: the swapchain and its frames, or X11 images
// (app/presentation_choice.hpp). Made for the framebuffer's size, waiting while the window
// starts minimised; recreated when that size changes or presentation reports it stale.
#pragma once

#include <optional>
#include <string>

#include "app/options.hpp"
#include "render/present.hpp"
#include "vk/swapchain.hpp"
#include "window/window.hpp"
#include "window/x11_frames.hpp"
#include "window/x11_image_present.hpp"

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
    // For the framebuffer's size now (waits for the device to be idle); `renderer` follows.
    // Keeps the old output while the window is minimised.
    void recreate(Renderer& renderer);
    PresentFrames::Status draw(Renderer& renderer, const FrameState& state, Screenshot* shot);
    // "present mode FIFO" or "X11 images".
    std::string describe() const;

  private:
    const vk::Device* device_;
    const Window* window_;
    const Log* log_;
    std::optional<vk::Swapchain> swapchain_;  // or, presenting X11 images:
    std::optional<X11ImagePresenter> x11_;
    VkExtent2D x11Extent_{};
    // After what they present to: destroyed first (they wait for the device to be idle).
    std::optional<PresentFrames> frames_;  // swapchain
    std::optional<X11Frames> images_;      // X11 images
};

}  // namespace crystals
