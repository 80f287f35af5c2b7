#include "present/window_output.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "present/presentation_choice.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "render/targets.hpp"

namespace crystals {

WindowOutput::WindowOutput(const Options& o, const vk::GpuInfo& gpu, const vk::Device& device,
                           const Surface& surface, const Window& window, const Log& log)
    : device_(&device), window_(&window), log_(&log), surface_(&surface) {
    const bool x11 = presentsX11Images(o.present, gpu, window.handle());
    if (x11) {
        const std::string plainBecause = x11PlainBecause();
        try {
            x11_.emplace(window.handle(), log, plainBecause);
        } catch (const Error& e) {  // the window layer states the fact; this is the option's
            throw Error("--present x11: " + std::string(e.what()) + " (use --present swapchain)");
        }
        vsyncLocked_ = "vsync: off, X11 images do not wait for it (--present swapchain)";
    } else {
        makeSwapchain(o.vsync);
        if (!swapchain_->presentModeFallback().empty())
            log.warning("--vsync off: " + swapchain_->presentModeFallback());
        const vk::Swapchain unsynced(device, surface, false, kColorFormat);  // creates nothing
        if (!unsynced.presentModeFallback().empty())
            vsyncLocked_ = "vsync: on, " + unsynced.presentModeFallback();
    }
    log.info(presentationText(o.present, x11));
    VkExtent2D extent = window.framebufferExtent();
    while (swapchain_ ? !swapchain_->recreate(extent) : extent.width == 0 || extent.height == 0) {
        glfwWaitEvents();  // minimised from the start
        extent = window.framebufferExtent();
    }
    if (swapchain_) {
        frames_.emplace(device, *swapchain_);
    } else {
        x11Extent_ = extent;
        images_.emplace(device, *x11_, extent);
    }
}

void WindowOutput::makeSwapchain(bool vsync) {
    swapchain_.emplace(*device_, *surface_, vsync, kColorFormat);
    log_->info("swapchain: " + swapchain_->describe());
}

void WindowOutput::setVsync(bool on) {
    if (!vsyncLocked_.empty() || on == vsync()) return;
    // One swapchain per surface: the frames and the old swapchain go before the new one.
    frames_.reset();  // waits for the device to be idle
    swapchain_.reset();
    makeSwapchain(on);
    while (!swapchain_->recreate(window_->framebufferExtent()))
        glfwWaitEvents();  // minimised since the click
    frames_.emplace(*device_, *swapchain_);
}

bool WindowOutput::vsync() const {
    return swapchain_ && swapchain_->presentMode() == VK_PRESENT_MODE_FIFO_KHR;
}

VkExtent2D WindowOutput::extent() const {
    return swapchain_ ? swapchain_->extent() : x11Extent_;
}

void WindowOutput::recreate(Renderer& renderer) {
    VkExtent2D extent = window_->framebufferExtent();
    if (swapchain_) {
        if (!frames_->recreate(extent)) return;  // minimised
        extent = swapchain_->extent();
    }
    if (extent.width != renderer.extent().width || extent.height != renderer.extent().height) {
        renderer.resize(extent);
        if (images_) {
            images_->resize(extent);
            x11Extent_ = extent;
        }
    }
    log_->info(std::string(swapchain_ ? "swapchain: " : "X11 images: ") +
               std::to_string(extent.width) + "x" + std::to_string(extent.height));
}

PresentFrames::Status WindowOutput::draw(Renderer& renderer, const FrameState& state,
                                         Screenshot* shot) {
    if (frames_) return frames_->draw(renderer, state, shot);
    images_->draw(renderer, state, shot);
    return PresentFrames::Status::Presented;
}

std::string WindowOutput::describe() const {
    return swapchain_
               ? std::string("present mode ") + vk::presentModeName(swapchain_->presentMode())
               : "X11 images";
}

}  // namespace crystals
