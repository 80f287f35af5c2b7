// The window's output stage: the swapchain and its frames, or X11 images
// (present/presentation_choice.hpp), one class each behind WindowOutput::Kind (window_output.cpp).
// Made for the framebuffer's size, waiting while the window starts minimised; recreated when
// that size changes or presentation reports it stale.
#pragma once

#include <memory>
#include <string>

#include "cli/options.hpp"
#include "core/non_copyable.hpp"
#include "present/present_frames.hpp"
#include "vk/swapchain.hpp"
#include "window/window.hpp"

namespace crystals {

class Log;

class WindowOutput : NonMovable {
  public:
    WindowOutput(const Options& o, const vk::GpuInfo& gpu, const vk::Device& device,
                 const Surface& surface, const Window& window, const Log& log);
    ~WindowOutput();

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
    const std::string& vsyncLocked() const;
    // The overlay's vsync box: the swapchain made again with the other present mode (waits
    // for the device to be idle). Only when vsyncLocked() is empty.
    void setVsync(bool on);

    class Kind;  // the operations above, one implementation per kind of output

  private:
    std::unique_ptr<Kind> kind_;
};

}  // namespace crystals
