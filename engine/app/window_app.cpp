// The window loop: events, script steps and gamepad; camera motion scaled by the frame time;
// one frame drawn and presented; the title's frames/s refreshed twice a second. Frames reach
// the window through the swapchain, or as X11 images for a CPU device on an X server without
// DRI3 (window/x11_image_present.hpp). The output is recreated when the framebuffer changes
// size or presentation reports it stale, and the loop sleeps in glfwWaitEvents while the window
// is minimised.
#include "app/window_app.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <numeric>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/simulation.hpp"
#include "app/vk_options.hpp"
#include "assets/asset_source.hpp"
#include "core/log.hpp"
#include "io/png.hpp"
#include "render/present.hpp"
#include "render/present_x11.hpp"
#include "render/targets.hpp"
#include "vk/check.hpp"
#include "vk/instance.hpp"
#include "vk/swapchain.hpp"
#include "window/input.hpp"
#include "window/window.hpp"
#include "window/x11_image_present.hpp"

namespace crystals {
namespace {

constexpr double kTitleRefreshSeconds = 0.5;
constexpr double kScriptFrameSeconds = 1.0 / 60.0;  // --script: frame k at k/60 s, as headless

// crystals-YYYYMMDD-HHMMSS-mmm.png in the working folder, never overwriting an earlier one.
std::filesystem::path screenshotPath() {
    using namespace std::chrono;
    const auto now = system_clock::now();
    const std::time_t seconds = system_clock::to_time_t(now);
    const auto ms = duration_cast<milliseconds>(now.time_since_epoch()).count() % 1000;
    std::tm local{};
    localtime_r(&seconds, &local);
    char stamp[64];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
    char name[96];
    std::snprintf(name, sizeof name, "crystals-%s-%03d", stamp, static_cast<int>(ms));
    std::filesystem::path path = std::string(name) + ".png";
    for (int n = 2; std::filesystem::exists(path); ++n)
        path = std::string(name) + "-" + std::to_string(n) + ".png";
    return path;
}

bool presentsX11Images(const Options& o, const vk::GpuInfo& gpu, GLFWwindow* window) {
    switch (o.present) {
        case Presentation::Swapchain:
            return false;
        case Presentation::X11Images:
            return true;
        case Presentation::Auto:
            break;
    }
    return gpu.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU && x11ServerLacksDri3(window);
}

class WindowApp {
  public:
    WindowApp(const Options& o, const Log& log, vk::ValidationReport& report)
        : o_(o),
          log_(log),
          window_(glfw_, {o.width, o.height, "Demo Math", o.fullscreen}),
          instance_(createInstanceFor(o, glfw_.surfaceExtensions(), log, report)),
          surface_(instance_, window_),
          gpu_(chooseGpuFor(o, vk::listGpus(instance_))),
          device_(gpu_, surface_, log),
          assets_(o.assets) {
        log.info(std::string("device: ") + gpu_.properties.deviceName);
        if (o.outGiven) checkWritable(framePath(o.out, 0));  // before any frame, as headless
        if (presentsX11Images(o, gpu_, window_.handle())) {
            x11_.emplace(window_.handle());
            log.info("presentation: X11 images (" +
                     std::string(o.present == Presentation::Auto
                                     ? "a CPU device on an X server without DRI3"
                                     : "--present x11") +
                     "; no vertical sync)");
        } else {
            swapchain_.emplace(device_, surface_, o.vsync, kColorFormat);
            if (!swapchain_->presentModeFallback().empty())
                log.warning("--vsync off: " + swapchain_->presentModeFallback());
            log.info("swapchain: " + swapchain_->describe());
            log.info("presentation: swapchain");
        }
        VkExtent2D extent = window_.framebufferExtent();
        while (swapchain_ ? !swapchain_->recreate(extent)
                          : extent.width == 0 || extent.height == 0) {
            glfwWaitEvents();  // minimised from the start
            extent = window_.framebufferExtent();
        }
        if (swapchain_) extent = swapchain_->extent();
        RendererConfig config{extent, chooseSampleCount(device_, o.msaa, log), o.effects};
        config.chain = o.chain;
        config.shaderDir = o.shaderDir;
        config.log = &log;
        renderer_.emplace(device_, assets_, config);
        if (swapchain_)
            frames_.emplace(device_, *swapchain_);
        else
            images_.emplace(device_, *x11_, extent);
        if (o.camera) {
            scene_.camera.position = o.camera->position;
            scene_.camera.direction = o.camera->direction;
        }
        glfwSetWindowUserPointer(window_.handle(), this);
        glfwSetKeyCallback(window_.handle(), [](GLFWwindow* w, int key, int, int action, int) {
            self(w).onKey(key, action);
        });
        glfwSetMouseButtonCallback(window_.handle(),
                                   [](GLFWwindow* w, int button, int action, int) {
                                       self(w).onMouseButton(button, action);
                                   });
        glfwSetCursorPosCallback(window_.handle(), [](GLFWwindow* w, double x, double y) {
            self(w).onCursor({x, y});
        });
    }

    int run();

  private:
    static WindowApp& self(GLFWwindow* w) {
        return *static_cast<WindowApp*>(glfwGetWindowUserPointer(w));
    }
    void onKey(int key, int action);
    void onMouseButton(int button, int action);
    void onCursor(glm::dvec2 position);
    void runScript(uint32_t tick);
    VkExtent2D outputExtent() const {
        return swapchain_ ? swapchain_->extent() : renderer_->extent();
    }
    void recreateOutput();
    PresentFrames::Status draw(const FrameState& state, Screenshot* shot);
    double wallClock() const { return glfwGetTime() - start_; }
    void updateTitle();
    std::string effectLabel(size_t i) const {
        return i < o_.effects.size() ? o_.effects[i] : "effect " + std::to_string(i + 1);
    }
    void saveScreenshot(const Screenshot& shot);

    const Options& o_;
    const Log& log_;
    GlfwLibrary glfw_;
    Window window_;
    vk::Instance instance_;
    Surface surface_;
    vk::GpuInfo gpu_;
    vk::Device device_;
    std::optional<vk::Swapchain> swapchain_;  // or, presenting X11 images:
    std::optional<X11ImagePresenter> x11_;
    AssetSource assets_;
    std::optional<Renderer> renderer_;
    // After the renderer: destroyed first (they wait for the device to be idle).
    std::optional<PresentFrames> frames_;  // swapchain
    std::optional<X11Frames> images_;      // X11 images

    SceneState scene_;
    InputState input_;
    Gamepads gamepads_;
    double now_ = 0.0;  // the clock of the frame being prepared
    bool screenshotWanted_ = false;
    size_t nextStep_ = 0;  // --script
    double start_ = glfwGetTime();
    uint32_t titleFrames_ = 0;
    double titleSince_ = 0.0;  // wall clock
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
        case KeyCommand::Kind::ToggleEffect: {
            const size_t i = static_cast<size_t>(command.effect);
            if (i >= renderer_->effectCount()) {
                log_.info("key " + std::to_string(i + 1) + ": the chain has " +
                          std::to_string(renderer_->effectCount()) + " effect(s)");
                break;
            }
            VK_CHECK(vkDeviceWaitIdle(device_));  // the chain's bindings change
            renderer_->setEffectEnabled(i, !renderer_->effectEnabled(i));
            log_.info("effect " + effectLabel(i) +
                      (renderer_->effectEnabled(i) ? " enabled" : " disabled"));
            updateTitle();
            break;
        }
        case KeyCommand::Kind::Screenshot:
            screenshotWanted_ = true;
            break;
        case KeyCommand::Kind::ToggleFullscreen:
            window_.toggleFullscreen();
            break;
        case KeyCommand::Kind::Quit:
            glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE);
            break;
        case KeyCommand::Kind::None:
            break;
    }
}

void WindowApp::onMouseButton(int button, int action) {
    if (button == GLFW_MOUSE_BUTTON_LEFT) input_.mouseButton(action == GLFW_PRESS);
}

void WindowApp::onCursor(glm::dvec2 position) {
    const VkExtent2D size = window_.windowSize();
    const glm::vec2 turn = input_.cursor(position, {size.width, size.height});
    if (turn != glm::vec2(0.0f)) turnCamera(scene_.camera, turn.x, turn.y);
}

// Steps of tick `tick` go through the same handlers as the GLFW callbacks.
void WindowApp::runScript(uint32_t tick) {
    using Kind = ScriptStep::Kind;
    for (; nextStep_ < o_.script.size() && o_.script[nextStep_].frame <= tick; ++nextStep_) {
        const ScriptStep& step = o_.script[nextStep_];
        const int key = step.key.empty() ? GLFW_KEY_UNKNOWN : glfwKeyForName(step.key).value_or(0);
        switch (step.kind) {
            case Kind::Tap:
                onKey(key, GLFW_PRESS);
                onKey(key, GLFW_RELEASE);
                break;
            case Kind::Press:
                onKey(key, GLFW_PRESS);
                break;
            case Kind::Release:
                onKey(key, GLFW_RELEASE);
                break;
            case Kind::Size:
                glfwSetWindowSize(window_.handle(), step.x, step.y);
                break;
            case Kind::Drag: {
                const glm::dvec2 from = input_.cursorPosition();
                onMouseButton(GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS);
                onCursor(from + glm::dvec2(step.x, step.y));
                onMouseButton(GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE);
                break;
            }
            case Kind::Iconify:
                glfwIconifyWindow(window_.handle());
                break;
            case Kind::Restore:
                glfwRestoreWindow(window_.handle());
                break;
            case Kind::Close:
                glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE);
                break;
        }
    }
}

void WindowApp::recreateOutput() {
    VK_CHECK(vkDeviceWaitIdle(device_));
    VkExtent2D extent = window_.framebufferExtent();
    if (swapchain_) {
        if (!swapchain_->recreate(extent)) return;  // minimised
        frames_->swapchainChanged();
        extent = swapchain_->extent();
    }
    if (extent.width != renderer_->extent().width || extent.height != renderer_->extent().height) {
        renderer_->resize(extent);
        if (images_) images_->resize(extent);
    }
    log_.info(std::string(swapchain_ ? "swapchain: " : "X11 images: ") +
              std::to_string(extent.width) + "x" + std::to_string(extent.height));
}

PresentFrames::Status WindowApp::draw(const FrameState& state, Screenshot* shot) {
    if (frames_) return frames_->draw(*renderer_, state, shot);
    images_->draw(*renderer_, state, shot);
    return PresentFrames::Status::Presented;
}

void WindowApp::updateTitle() {
    const double now = wallClock();
    const double elapsed = now - titleSince_;
    char fps[64] = "";
    if (elapsed > 0 && titleFrames_ > 0)
        std::snprintf(fps, sizeof fps, " - %.1f frames/s", titleFrames_ / elapsed);
    std::string effects;
    for (size_t i = 0; i < renderer_->effectCount(); ++i)
        effects += (effects.empty() ? "" : ", ") + effectLabel(i) +
                   (renderer_->effectEnabled(i) ? "" : " (off)");
    window_.setTitle("Demo Math" + std::string(fps) +
                     " - effects: " + (effects.empty() ? "none" : effects));
    titleFrames_ = 0;
    titleSince_ = now;
}

void WindowApp::saveScreenshot(const Screenshot& shot) {
    const std::filesystem::path path = screenshotPath();
    writePng(path, shot.width, shot.height, shot.rgba, false);
    log_.normal("screenshot: wrote " + path.string() + " (" + std::to_string(shot.width) + "x" +
                std::to_string(shot.height) + ")");
}

int WindowApp::run() {
    const bool scripted = !o_.script.empty();
    std::map<uint32_t, std::vector<char>> events;  // --events, by frame drawn
    for (const KeyEvent& e : o_.events) events[e.frame].push_back(e.key);
    const bool outPattern = o_.outGiven && isFramePattern(o_.out);
    uint32_t eventsDone = 0;  // frames whose --events were pressed (a frame may be drawn again)
    const float sensitivity = static_cast<float>(o_.sensitivity) / 100.0f;
    std::vector<double> frameSeconds;
    double lastFrameWall = 0.0;
    double last = 0.0;  // the previous frame's clock
    bool stale = false;
    uint32_t frame = 0;
    start_ = glfwGetTime();
    updateTitle();
    for (uint32_t tick = 0; !glfwWindowShouldClose(window_.handle()); ++tick) {
        now_ = scripted ? tick * kScriptFrameSeconds : wallClock();
        glfwPollEvents();
        runScript(tick);
        if (glfwWindowShouldClose(window_.handle())) break;

        const VkExtent2D fb = window_.framebufferExtent();
        if (fb.width == 0 || fb.height == 0 || window_.iconified()) {
            // Minimised (0x0 on some systems, iconified with its size kept on X11): sleep until
            // something happens; a script keeps its pace.
            if (scripted)
                glfwWaitEventsTimeout(kScriptFrameSeconds);
            else
                glfwWaitEvents();
            continue;
        }
        if (stale || fb.width != outputExtent().width || fb.height != outputExtent().height) {
            recreateOutput();
            stale = false;
        }

        // Motion: keys and the left stick move, the right stick turns, all per second.
        const float dt = static_cast<float>(std::clamp(now_ - last, 0.0, 0.25));
        last = now_;
        const GamepadSample pad = gamepads_.poll();
        for (size_t i = 0; i < pad.buttons.size(); ++i)
            if (pad.buttons[i]) pressKey(scene_, "FGH"[i], now_);
        const Motion keys = input_.keyboardMotion();
        const float step = kMoveSpeed * dt;
        if (keys.forward != 0.0f || keys.right != 0.0f)
            moveCamera(scene_.camera, keys.forward * step, keys.right * step);
        if (pad.move.forward != 0.0f || pad.move.right != 0.0f)
            moveCamera(scene_.camera, pad.move.forward * step * sensitivity,
                       pad.move.right * step * sensitivity);
        if (pad.turn != glm::vec2(0.0f))
            turnCamera(scene_.camera, pad.turn.x * kStickTurnRadiansPerSecond * dt * sensitivity,
                       pad.turn.y * kStickTurnRadiansPerSecond * dt * sensitivity);

        for (; eventsDone <= frame; ++eventsDone)
            if (const auto it = events.find(eventsDone); it != events.end())
                for (const char key : it->second) pressKey(scene_, key, now_);

        const VkExtent2D extent = outputExtent();
        FrameState state =
            makeFrameState(scene_, now_, frame, extent.width, extent.height, o_.fovDegrees);
        const glm::dvec2 cursor = input_.cursorPosition();
        const VkExtent2D size = window_.windowSize();
        if (size.width > 0 && size.height > 0)  // GL window coordinates: pixels, origin bottom-left
            state.mouse = {cursor.x * extent.width / size.width,
                           extent.height - cursor.y * extent.height / size.height};

        // --out: every frame of a pattern, else the last of --frames.
        const bool writeOut =
            o_.outGiven && (outPattern || (o_.framesGiven && frame + 1 == o_.frames));
        Screenshot shot;
        const auto status = draw(state, screenshotWanted_ || writeOut ? &shot : nullptr);
        if (status == PresentFrames::Status::OutOfDate) {
            stale = true;  // drawn again after recreation; a screenshot stays wanted
            continue;
        }
        stale = status == PresentFrames::Status::Stale;
        if (screenshotWanted_) {
            saveScreenshot(shot);
            screenshotWanted_ = false;
        }
        if (writeOut) {
            const std::string path = framePath(o_.out, frame);
            writePng(path, shot.width, shot.height, shot.rgba, false);
            if (!outPattern) log_.normal("wrote " + path);
        }
        const double wall = wallClock();
        if (frame > 0) frameSeconds.push_back(wall - lastFrameWall);
        lastFrameWall = wall;
        ++frame;
        if (o_.framesGiven && frame >= o_.frames)
            glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE);
        ++titleFrames_;
        if (wall - titleSince_ >= kTitleRefreshSeconds) updateTitle();
    }

    if (outPattern && frame > 0)
        log_.normal("wrote " + std::to_string(frame) + " frames as " + o_.out);
    if (!frameSeconds.empty()) {
        const double total = std::accumulate(frameSeconds.begin(), frameSeconds.end(), 0.0);
        std::sort(frameSeconds.begin(), frameSeconds.end());
        char line[256];
        const std::string presentation =
            swapchain_
                ? std::string("present mode ") + vk::presentModeName(swapchain_->presentMode())
                : "X11 images";
        std::snprintf(line, sizeof line,
                      "window: %u frames presented, %.2f frames/s after the first (median %.2f "
                      "ms, p95 %.2f ms), %ux%u, %s",
                      frame, frameSeconds.size() / total,
                      1000.0 * frameSeconds[frameSeconds.size() / 2],
                      1000.0 * frameSeconds[frameSeconds.size() * 95 / 100], outputExtent().width,
                      outputExtent().height, presentation.c_str());
        log_.normal(line);
    }
    return 0;
}

}  // namespace

int runWindow(const Options& options, const Log& log, vk::ValidationReport& report) {
    WindowApp app(options, log, report);
    return app.run();
}

}  // namespace crystals
