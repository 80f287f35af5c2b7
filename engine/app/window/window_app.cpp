// The window loop: events, script steps and gamepad; the camera moved by the frame time; one
// frame drawn and presented (present/window_output.hpp), which is recreated when the framebuffer
// changes size or presentation reports it stale; the loop sleeps in glfwWaitEvents while the
// window is minimised or, on Wayland, while the compositor does not show it.
#include "app/window/run_window.hpp"

#include "app/shared/frame_stats.hpp"
#include "app/shared/provenance.hpp"
#include "app/shared/render_setup.hpp"
#include "app/shared/resident_pages.hpp"
#include "app/window/screenshot.hpp"
#include "app/window/window_app.hpp"
#include "cli/option_wording.hpp"
#include "core/error.hpp"

namespace crystals {

WindowApp::WindowApp(const Options& o, const Log& log, vk::ValidationReport& report)
    : o_(o),
      log_(log),
      window_(glfw_, {o.width, o.height, kWindowTitle, o.fullscreen}),
      instance_(createInstanceFor(o, glfw_.surfaceExtensions(), log, report)),
      surface_(instance_, window_),
      run_(o, instance_, surface_, log),
      assets_(openAssets(o)),
      overlay_(o, run_.gpu().properties.deviceName, true),
      scene_(startScene(o)),
      events_(o.events),
      script_(o.script, window_.handle(), *this, input_),
      motion_(o.sensitivity),
      title_(window_) {
    if (o.out) out_.emplace(*o.out, o.frames, log);  // checked before any frame, as headless
    output_.emplace(o, run_.gpu(), run_, surface_, window_, log);
    overlay_.setVsync(output_->vsync(), output_->vsyncLocked());
    startRenderer(renderer_, o, output_->extent(), run_, assets_, log, overlay_.atlas());
    provenance_ = provenanceFields(o, run_.gpu(), renderer_->samples());
    if (out_) out_->setProvenance(provenance_);
    forwardInput(window_.handle(), *this);
}

// Minimised (0x0 on some systems, iconified with its size kept on X11; on Wayland, no frame
// callback): sleeps until something happens, a script keeping its pace; true if it slept.
bool WindowApp::sleepWhileUnseen(bool scripted) {
    const VkExtent2D fb = window_.framebufferExtent();
    if (fb.width != 0 && fb.height != 0 && !window_.iconified() && !wayland_.hidden(wallClock()))
        return false;
    if (scripted)
        glfwWaitEventsTimeout(1.0 / kFixedFrameRate);
    else
        glfwWaitEvents();
    return true;
}

// The gamepad, the keys held (the camera's motion) and --events, for the frame about to be drawn.
void WindowApp::takeInput(uint32_t frame) {
    const GamepadSample pad = gamepads_.poll();
    if (pad.toggleOverlay) toggleOverlay();
    for (size_t i = 0; i < pad.buttons.size(); ++i)
        if (pad.buttons[i]) triggerCrystal(scene_, i, now_);
    motion_.update(scene_.camera, now_, input_.keyboardMotion(), pad);
    events_.pressThrough(frame, scene_, now_);  // once, though a frame may be drawn again
}

// The frame's state with the overlay built over it; what its controls asked for in `actions`.
FrameState WindowApp::overlaidFrameState(uint32_t frame, double frameMs, OverlayActions& actions) {
    FrameState state = frameState(frame);
    state.overlay = overlay_.build(scene_, state, fov_, *renderer_, float(frameMs),
                                   overlayInput(float(frameMs / 1000.0)), actions);
    if (const auto layout = overlay_.layoutChange()) log_.info(*layout);
    if (log_.enabled(LogLevel::Debug))
        if (const auto controls = overlay_.controlsChange()) log_.debug(*controls);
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

        if (sleepWhileUnseen(scripted)) continue;
        const VkExtent2D fb = window_.framebufferExtent();
        const VkExtent2D extent = output_->extent();
        if (stale || fb.width != extent.width || fb.height != extent.height) {
            output_->recreate(*renderer_);
            stale = false;
        }

        takeInput(frame);

        // --out: every frame of a pattern, else the last of --frames.
        const bool writeOut = out_ && out_->wants(frame);
        Screenshot shot;
        OverlayActions actions;
        const FrameState state = overlaidFrameState(
            frame, scripted ? 1000.0 / kFixedFrameRate : lastIntervalMs, actions);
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
            saveScreenshot(shot, log_, provenance_, frame);
            screenshotWanted_ = false;
        }
        if (writeOut) out_->write(frame, shot.width, shot.height, shot.rgba, false);
        const double wall = wallClock();
        lastIntervalMs = 1000.0 * (wall - lastFrame);
        lastFrame = wall;
        times.frameDone(wall);
        if (++frame == 1) releaseStartUpPages(log_, StartUpMoment::FirstFrameDone);
        if (o_.frames && frame >= *o_.frames) glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE);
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

int runWindow(const Options& options, const Log& log, vk::ValidationReport& report) {
    WindowApp app(options, log, report);
    return app.run();
}

}  // namespace crystals
