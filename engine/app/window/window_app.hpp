// The window loop's state: the desktop demo's window, device, renderer and input, one object
// for the loop (window_app.cpp) and its input handlers (window_input.cpp).
#pragma once

#include <cstdint>
#include <optional>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/headless/frame_output.hpp"
#include "app/input/camera_motion.hpp"
#include "app/input/glfw_callbacks.hpp"
#include "app/input/input.hpp"
#include "app/input/script_playback.hpp"
#include "app/overlay/overlay.hpp"
#include "app/shared/event_playback.hpp"
#include "app/shared/render_setup.hpp"
#include "app/shared/simulation.hpp"
#include "app/window/window_stats.hpp"
#include "assets/asset_source.hpp"
#include "cli/options.hpp"
#include "core/log.hpp"
#include "present/wayland_frames.hpp"
#include "present/window_output.hpp"
#include "render/renderer.hpp"
#include "vk/device.hpp"
#include "vk/instance.hpp"
#include "vk/physical_device.hpp"
#include "window/window.hpp"

namespace crystals {

class WindowApp final : public InputHandler {
  public:
    WindowApp(const Options& o, const Log& log, vk::ValidationReport& report);

    int run();

  private:
    // The loop's steps (window_app.cpp).
    bool sleepWhileUnseen(bool scripted);
    void takeInput(uint32_t frame);
    FrameState overlaidFrameState(uint32_t frame, double frameMs, OverlayActions& actions);
    // Input and the overlay's controls (window_input.cpp).
    void onKey(int key, int action) override;
    void onMouseButton(int button, int action) override;
    void onCursor(glm::dvec2 position) override;
    void toggleEffect(size_t i);
    void toggleOverlay();
    FrameState frameState(uint32_t frame) const;
    OverlayInput overlayInput(float seconds);
    glm::vec2 cursorInFrame() const;  // frame pixels from the top left
    void apply(const OverlayActions& actions);
    double wallClock() const { return glfwGetTime() - start_; }

    const Options& o_;
    const Log& log_;
    GlfwLibrary glfw_;
    Window window_;
    WaylandFrames wayland_{window_.handle()};  // frame callbacks, the compositor's connection
    vk::Instance instance_;
    Surface surface_;
    RunDevice run_;  // the GPU, its pipeline cache and the device (app/shared/render_setup.hpp)
    AssetSource assets_;
    Overlay overlay_;  // before the renderer, which takes its font
    std::optional<Renderer> renderer_;
    // Made before the renderer (which takes its size) but destroyed first: its frames wait for
    // the device to be idle.
    std::optional<WindowOutput> output_;

    SceneState scene_;
    EventPlayback events_;
    std::optional<FrameOutput> out_;        // --out
    std::vector<PngTextField> provenance_;  // what draws the frames, for screenshots
    InputState input_;
    ScriptPlayback script_;
    Gamepads gamepads_;
    CameraMotion motion_;
    WindowTitle title_;
    double now_ = 0.0;           // the clock of the frame being prepared
    float fov_ = o_.fovDegrees;  // the overlay's slider changes it
    // The left button for the overlay: a press is seen by one frame even when the release
    // comes before it (a quick click).
    bool leftHeld_ = false, leftPressed_ = false;
    bool screenshotWanted_ = false;
    double start_ = glfwGetTime();
};

}  // namespace crystals
