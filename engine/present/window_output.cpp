#include "present/window_output.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <optional>

#include "core/error.hpp"
#include "core/log.hpp"
#include "present/presentation_choice.hpp"
#include "present/x11_frames.hpp"
#include "present/x11_image_present.hpp"
#include "render/targets.hpp"

namespace crystals {

class WindowOutput::Kind {
  public:
    explicit Kind(std::string vsyncLocked) : vsyncLocked_(std::move(vsyncLocked)) {}
    virtual ~Kind() = default;
    virtual VkExtent2D extent() const = 0;
    virtual void recreate(Renderer& renderer) = 0;
    virtual PresentFrames::Status draw(Renderer& renderer, const FrameState& state,
                                       Screenshot* shot) = 0;
    virtual std::string describe() const = 0;
    virtual bool vsync() const = 0;
    virtual void setVsync(bool on) = 0;
    const std::string& vsyncLocked() const { return vsyncLocked_; }

  private:
    std::string vsyncLocked_;
};

namespace {

bool differs(VkExtent2D a, VkExtent2D b) {
    return a.width != b.width || a.height != b.height;
}

std::string sizeText(VkExtent2D extent) {
    return std::to_string(extent.width) + "x" + std::to_string(extent.height);
}

// Why the present mode cannot be switched: a surface that offers only FIFO.
std::string swapchainVsyncLock(const vk::Device& device, const Surface& surface) {
    const vk::Swapchain unsynced(device, surface, false, kColorFormat);  // creates nothing
    return unsynced.presentModeFallback().empty() ? ""
                                                  : "vsync: on, " + unsynced.presentModeFallback();
}

// The swapchain and its frames in flight; made again with the other present mode for vsync.
class SwapchainOutput final : public WindowOutput::Kind {
  public:
    // `presentation`: the line that says how frames are shown, logged once the swapchain is
    // chosen and before the wait for a window that starts minimised.
    SwapchainOutput(const Options& o, const vk::Device& device, const Surface& surface,
                    const Window& window, const Log& log, const std::string& presentation)
        : Kind(swapchainVsyncLock(device, surface)),
          device_(&device),
          window_(&window),
          log_(&log),
          surface_(&surface) {
        makeSwapchain(o.vsync);
        if (!swapchain_->presentModeFallback().empty())
            log.warning("--vsync off: " + swapchain_->presentModeFallback());
        log.info(presentation);
        while (!swapchain_->recreate(window.framebufferExtent()))
            glfwWaitEvents();  // minimised from the start
        frames_.emplace(device, *swapchain_);
    }

    VkExtent2D extent() const override { return swapchain_->extent(); }
    void recreate(Renderer& renderer) override {
        if (!frames_->recreate(window_->framebufferExtent())) return;  // minimised
        const VkExtent2D extent = swapchain_->extent();
        if (differs(extent, renderer.extent())) renderer.resize(extent);
        log_->info("swapchain: " + sizeText(extent));
    }
    PresentFrames::Status draw(Renderer& renderer, const FrameState& state,
                               Screenshot* shot) override {
        return frames_->draw(renderer, state, shot);
    }
    std::string describe() const override {
        return std::string("present mode ") + vk::presentModeName(swapchain_->presentMode());
    }
    bool vsync() const override { return swapchain_->presentMode() == VK_PRESENT_MODE_FIFO_KHR; }
    void setVsync(bool on) override {
        if (!vsyncLocked().empty() || on == vsync()) return;
        // One swapchain per surface: the frames and the old swapchain go before the new one.
        frames_.reset();  // waits for the device to be idle
        swapchain_.reset();
        makeSwapchain(on);
        while (!swapchain_->recreate(window_->framebufferExtent()))
            glfwWaitEvents();  // minimised since the click
        frames_.emplace(*device_, *swapchain_);
    }

  private:
    void makeSwapchain(bool vsync) {
        swapchain_.emplace(*device_, *surface_, vsync, kColorFormat);
        log_->info("swapchain: " + swapchain_->describe());
    }

    const vk::Device* device_;
    const Window* window_;
    const Log* log_;
    const Surface* surface_;
    // Both remade by setVsync(), the frames (which wait for the device) first.
    std::optional<vk::Swapchain> swapchain_;
    std::optional<PresentFrames> frames_;
};

X11ImagePresenter presenterFor(const Window& window, const Log& log) {
    // Outside the try: a bad CRYSTALS_X11_SHM is the variable's error, not --present's.
    const std::string plainBecause = x11PlainBecause();
    try {
        return X11ImagePresenter(window.handle(), log, plainBecause);
    } catch (const Error& e) {  // the window layer states the fact; this is the option's
        throw Error("--present x11: " + std::string(e.what()) + " (use --present swapchain)");
    }
}

// `presentation` logged, then the framebuffer's size once the window is not minimised.
VkExtent2D shownExtent(const Window& window, const Log& log, const std::string& presentation) {
    log.info(presentation);
    VkExtent2D extent = window.framebufferExtent();
    while (extent.width == 0 || extent.height == 0) {
        glfwWaitEvents();  // minimised from the start
        extent = window.framebufferExtent();
    }
    return extent;
}

// Frames put to the window as X11 images: no swapchain, no vertical blank.
class X11Output final : public WindowOutput::Kind {
  public:
    X11Output(const vk::Device& device, const Window& window, const Log& log,
              const std::string& presentation)
        : Kind("vsync: off, X11 images do not wait for it (--present swapchain)"),
          window_(&window),
          log_(&log),
          presenter_(presenterFor(window, log)),
          extent_(shownExtent(window, log, presentation)),
          images_(device, presenter_, extent_) {}

    VkExtent2D extent() const override { return extent_; }
    void recreate(Renderer& renderer) override {
        const VkExtent2D extent = window_->framebufferExtent();
        if (differs(extent, renderer.extent())) {
            // The X11 frames first: their pending frame may be read from the renderer's images.
            images_.resize(extent);
            renderer.resize(extent);
            extent_ = extent;
        }
        log_->info("X11 images: " + sizeText(extent));
    }
    PresentFrames::Status draw(Renderer& renderer, const FrameState& state,
                               Screenshot* shot) override {
        images_.draw(renderer, state, shot);
        return PresentFrames::Status::Presented;
    }
    std::string describe() const override { return "X11 images"; }
    bool vsync() const override { return false; }
    void setVsync(bool) override {}  // locked

  private:
    const Window* window_;
    const Log* log_;
    X11ImagePresenter presenter_;
    VkExtent2D extent_;
    X11Frames images_;  // after what it presents to: destroyed first (waits for the device)
};

}  // namespace

WindowOutput::WindowOutput(const Options& o, const vk::GpuInfo& gpu, const vk::Device& device,
                           const Surface& surface, const Window& window, const Log& log) {
    const bool x11 = presentsX11Images(o.present, gpu, window.handle());
    const std::string presentation = presentationText(o.present, x11);
    if (x11)
        kind_ = std::make_unique<X11Output>(device, window, log, presentation);
    else
        kind_ = std::make_unique<SwapchainOutput>(o, device, surface, window, log, presentation);
}

WindowOutput::~WindowOutput() = default;

VkExtent2D WindowOutput::extent() const {
    return kind_->extent();
}

void WindowOutput::recreate(Renderer& renderer) {
    kind_->recreate(renderer);
}

PresentFrames::Status WindowOutput::draw(Renderer& renderer, const FrameState& state,
                                         Screenshot* shot) {
    return kind_->draw(renderer, state, shot);
}

std::string WindowOutput::describe() const {
    return kind_->describe();
}

bool WindowOutput::vsync() const {
    return kind_->vsync();
}

const std::string& WindowOutput::vsyncLocked() const {
    return kind_->vsyncLocked();
}

void WindowOutput::setVsync(bool on) {
    kind_->setVsync(on);
}

}  // namespace crystals
