// The window loop: events, script steps and gamepad; the camera moved by the frame time; one
// frame drawn and presented (app/window_output.hpp), which is recreated when the framebuffer
// changes size or presentation reports it stale; the loop sleeps in glfwWaitEvents while the
// window is minimised or, on Wayland, while the compositor does not show it.
#include "app/window_app.hpp"

#include <optional>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/camera_motion.hpp"
#include "app/event_playback.hpp"
#include "app/frame_output.hpp"
#include "app/frame_stats.hpp"
#include "app/glfw_callbacks.hpp"
#include "app/overlay.hpp"
#include "app/render_setup.hpp"
#include "app/screenshot.hpp"
#include "app/script_playback.hpp"
#include "app/simulation.hpp"
#include "app/window_controls.hpp"
#include "app/window_output.hpp"
#include "app/window_stats.hpp"
#include "assets/asset_source.hpp"
#include "cli/option_wording.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "vk/instance.hpp"
#include "window/input.hpp"
#include "window/wayland_frames.hpp"
#include "window/window.hpp"

namespace crystals {
namespace {

class WindowApp final : public InputHandler {
  public:
    WindowApp(const Options& o, const Log& log, vk::ValidationReport& report)
        : o_(o),
          log_(log),
          window_(glfw_, {o.width, o.height, kWindowTitle, o.fullscreen}),
          instance_(createInstanceFor(o, glfw_.surfaceExtensions(), log, report)),
          surface_(instance_, window_),
          gpu_(chooseGpuFor(o, vk::listGpus(instance_))),
          device_(gpu_, surface_, log),
          assets_(openAssets(o)),
          overlay_(o, gpu_.properties.deviceName, true),
          scene_(startScene(o)),
          events_(o.events),
          script_(o.script, window_.handle(), *this, input_),
          motion_(o.sensitivity),
          title_(window_) {
        log.info(std::string("device: ") + gpu_.properties.deviceName);
        if (o.outGiven) {
            out_.emplace(o.out, o.framesGiven ? std::optional(o.frames) : std::nullopt, log);
            out_->checkWritable();  // before any frame, as headless
        }
        output_.emplace(o, gpu_, device_, surface_, window_, log);
        overlay_.setVsync(output_->vsync(), output_->vsyncLocked());
        RendererConfig config = rendererConfig(o, output_->extent(), device_, log);
        config.overlayAtlas = overlay_.atlas();
        wordedAsChainOptions([&] { renderer_.emplace(device_, assets_, config); });
        forwardInput(window_.handle(), *this);
    }

    int run();

  private:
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
    vk::GpuInfo gpu_;
    vk::Device device_;
    AssetSource assets_;
    Overlay overlay_;  // before the renderer, which takes its font
    std::optional<Renderer> renderer_;
    // Made before the renderer (which takes its size) but destroyed first: its frames wait for
    // the device to be idle.
    std::optional<WindowOutput> output_;

    SceneState scene_;
    EventPlayback events_;
    std::optional<FrameOutput> out_;  // --out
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

void WindowApp::onKey(int key, int action) {
    if (action == GLFW_REPEAT) return;
    input_.key(key, action == GLFW_PRESS);
    if (action != GLFW_PRESS) return;
    const KeyCommand command = commandForKey(key);
    switch (command.kind) {
        case KeyCommand::Kind::Animate:
            pressKey(scene_, command.animation, now_);
            break;
        case KeyCommand::Kind::ToggleEffect:
            toggleEffect(static_cast<size_t>(command.effect));
            break;
        case KeyCommand::Kind::Screenshot:
            screenshotWanted_ = true;
            break;
        case KeyCommand::Kind::ToggleFullscreen:
            window_.toggleFullscreen();
            break;
        case KeyCommand::Kind::ToggleOverlay:
            toggleOverlay();
            break;
        case KeyCommand::Kind::Quit:
            glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE);
            break;
        case KeyCommand::Kind::None:
            break;
    }
}

void WindowApp::onMouseButton(int button, int action) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    const bool pressed = action == GLFW_PRESS;
    leftHeld_ = pressed;
    leftPressed_ = leftPressed_ || pressed;
    // A press over the panel is the panel's: no camera drag starts.
    if (!pressed || !overlay_.covers(cursorInFrame())) input_.mouseButton(pressed);
}

void WindowApp::toggleOverlay() {
    overlay_.toggle();
    log_.info(overlay_.shown() ? "overlay shown" : "overlay hidden");
}

glm::vec2 WindowApp::cursorInFrame() const {
    const VkExtent2D extent = output_->extent();
    const VkExtent2D size = window_.windowSize();
    if (size.width == 0 || size.height == 0) return glm::vec2(-1.0f);
    const glm::dvec2 cursor = input_.cursorPosition();
    return glm::vec2(cursor.x * extent.width / size.width, cursor.y * extent.height / size.height);
}

OverlayInput WindowApp::overlayInput(float seconds) {
    const VkExtent2D extent = output_->extent();
    OverlayInput in;
    in.displaySize = {float(extent.width), float(extent.height)};
    in.contentScale = window_.contentScale();
    in.deltaSeconds = seconds;
    in.mouse = cursorInFrame();
    in.mouseDown = leftHeld_ || leftPressed_;
    leftPressed_ = false;
    return in;
}

void WindowApp::apply(const OverlayActions& actions) {
    if (actions.trigger && triggerCrystal(scene_, *actions.trigger, now_))
        log_.info(std::string(kCrystals[*actions.trigger].name) + " started from the overlay");
    if (actions.fovDegrees) fov_ = *actions.fovDegrees;
    if (const auto& m = actions.uniform)  // before any edit of the chain moves the effects
        renderer_->setEffectUniform(m->effect, m->uniform, m->component, m->value);
    if (actions.toggleEffect) toggleEffect(*actions.toggleEffect);
    if (actions.chainEdit && editChainAndLog(*renderer_, *actions.chainEdit, log_))
        title_.refresh(wallClock(), *renderer_);
    if (actions.samples) setSamplesAndLog(*renderer_, *actions.samples, log_);
    if (actions.toggleVsync) setVsyncAndLog(*output_, overlay_, !output_->vsync(), log_);
    if (actions.vsyncLockedClicked) log_.info(output_->vsyncLocked());
}

void WindowApp::onCursor(glm::dvec2 position) {
    const VkExtent2D size = window_.windowSize();
    const glm::vec2 turn = input_.cursor(position, {size.width, size.height});
    if (turn != glm::vec2(0.0f)) turnCamera(scene_.camera, turn.x, turn.y);
}

void WindowApp::toggleEffect(size_t i) {
    if (toggleEffectAndLog(*renderer_, i, log_)) title_.refresh(wallClock(), *renderer_);
}

FrameState WindowApp::frameState(uint32_t frame) const {
    const VkExtent2D extent = output_->extent();
    FrameState state = makeFrameState(scene_, now_, frame, extent.width, extent.height, fov_);
    const glm::dvec2 cursor = input_.cursorPosition();
    const VkExtent2D size = window_.windowSize();
    if (size.width > 0 && size.height > 0)  // GL window coordinates: pixels, origin bottom-left
        state.mouse = {cursor.x * extent.width / size.width,
                       extent.height - cursor.y * extent.height / size.height};
    return state;
}

int WindowApp::run() {
    const bool scripted = !o_.script.empty();
    FrameTimes times(0.0, true);  // wall clock; the closing line's median needs every interval
    double lastFrame = 0.0;       // wall clock of the last frame drawn
    // The interval between the last two frames presented, as the title counts frames: the
    // overlay's frame time (not the moments between a draw and the next frame's start).
    double lastIntervalMs = 0.0;
    bool stale = false;
    uint32_t frame = 0;
    start_ = glfwGetTime();
    title_.refresh(wallClock(), *renderer_);
    for (uint32_t tick = 0; !glfwWindowShouldClose(window_.handle()); ++tick) {
        now_ = scripted ? fixedFrameTime(tick) : wallClock();
        glfwPollEvents();
        if (const auto lost = wayland_.connectionError()) throw Error(*lost);
        script_.play(tick);
        if (glfwWindowShouldClose(window_.handle())) break;

        const VkExtent2D fb = window_.framebufferExtent();
        if (fb.width == 0 || fb.height == 0 || window_.iconified() ||
            wayland_.hidden(wallClock())) {
            // Minimised (0x0 on some systems, iconified with its size kept on X11; on Wayland,
            // no frame callback): sleep until something happens; a script keeps its pace.
            if (scripted)
                glfwWaitEventsTimeout(1.0 / kFixedFrameRate);
            else
                glfwWaitEvents();
            continue;
        }
        const VkExtent2D extent = output_->extent();
        if (stale || fb.width != extent.width || fb.height != extent.height) {
            output_->recreate(*renderer_);
            stale = false;
        }

        const GamepadSample pad = gamepads_.poll();
        if (pad.toggleOverlay) toggleOverlay();
        for (size_t i = 0; i < pad.buttons.size(); ++i)
            if (pad.buttons[i]) triggerCrystal(scene_, i, now_);
        motion_.update(scene_.camera, now_, input_.keyboardMotion(), pad);
        events_.pressThrough(frame, scene_, now_);  // once, though a frame may be drawn again

        // --out: every frame of a pattern, else the last of --frames.
        const bool writeOut = out_ && out_->wants(frame);
        Screenshot shot;
        FrameState state = frameState(frame);
        OverlayActions actions;
        const double frameMs = scripted ? 1000.0 / kFixedFrameRate : lastIntervalMs;
        state.overlay = overlay_.build(scene_, state, fov_, *renderer_, float(frameMs),
                                       overlayInput(float(frameMs / 1000.0)), actions);
        if (const auto layout = overlay_.layoutChange()) log_.info(*layout);
        if (log_.enabled(LogLevel::Debug))
            if (const auto controls = overlay_.controlsChange()) log_.debug(*controls);
        wayland_.beforePresent();
        const auto status =
            output_->draw(*renderer_, state, screenshotWanted_ || writeOut ? &shot : nullptr);
        apply(actions);
        if (status == PresentFrames::Status::OutOfDate) {
            stale = true;  // drawn again after recreation; a screenshot stays wanted
            continue;
        }
        wayland_.presented(wallClock());
        stale = status == PresentFrames::Status::Stale;
        if (screenshotWanted_) {
            saveScreenshot(shot, log_);
            screenshotWanted_ = false;
        }
        if (writeOut) out_->write(frame, shot.width, shot.height, shot.rgba, false);
        const double wall = wallClock();
        lastIntervalMs = 1000.0 * (wall - lastFrame);
        lastFrame = wall;
        times.frameDone(wall);
        ++frame;
        if (o_.framesGiven && frame >= o_.frames)
            glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE);
        title_.frameDrawn(wall, *renderer_);
    }

    // GLFW ends the loop with a close request when the compositor goes away: not a quit.
    if (const auto lost = wayland_.connectionError(true)) throw Error(*lost);
    if (out_) out_->finish(frame);
    const std::string summary = windowSummary(frame, times, output_->extent(), output_->describe());
    if (!summary.empty()) log_.normal(summary);
    if (overlay_.shown()) log_.debug(overlayFrameLine(overlay_.data().frame));
    return 0;
}

}  // namespace

int runWindow(const Options& options, const Log& log, vk::ValidationReport& report) {
    WindowApp app(options, log, report);
    return app.run();
}

}  // namespace crystals
