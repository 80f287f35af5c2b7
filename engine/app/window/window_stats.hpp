// What the window says about its frames: the title (frames/s and the effects, refreshed
// twice a second) and the closing statistics line.
#pragma once

#include <cstdint>
#include <string>

#include "app/overlay/overlay_data.hpp"
#include "app/shared/frame_stats.hpp"
#include "render/renderer.hpp"
#include "window/window.hpp"

namespace crystals {

inline constexpr const char* kWindowTitle = "Demo Math";

// The chain for the title and the log: "copy, invert (off)", or "none".
std::string describeChain(const Renderer& renderer);

class WindowTitle {
  public:
    // `window` must outlive the title.
    explicit WindowTitle(Window& window) : window_(&window) {}

    // Sets the title now: the frames/s since the last refresh, and each effect, on or off.
    void refresh(double now, const Renderer& renderer);
    // Counts a frame drawn at `now`, refreshing when the last refresh is half a second old.
    void frameDrawn(double now, const Renderer& renderer);

  private:
    Window* window_;
    uint32_t frames_ = 0;  // since `since_`
    double since_ = 0.0;
};

// "window: N frames presented, F frames/s after the first (median, p95), WxH, PRESENTATION";
// empty when fewer than two frames were drawn.
std::string windowSummary(uint32_t frames, const FrameTimes& times, VkExtent2D extent,
                          const std::string& presentation);

// "overlay: last shown F frames/s, frame time T ms": what the overlay's frame panel showed
// last, logged at debug level on closing (the window tests compare it with the closing line).
std::string overlayFrameLine(const FramePanel& shown);

}  // namespace crystals
