#include "present/x11_image_present.hpp"

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <dlfcn.h>

#include <bit>
#include <string>

#include "core/error.hpp"
#include "core/log.hpp"
#include "present/x11_pixels.hpp"
#include "present/x11_shm_images.hpp"

namespace crystals {
namespace {

// GLFW's native X11 accessors, looked up at run time: a GLFW built for Wayland only lacks them,
// and the program must still start there.
struct GlfwX11 {
    Display* display = nullptr;
    Window window = 0;
};

GlfwX11 glfwX11(GLFWwindow* window) {
    using GetDisplay = Display* (*)();
    using GetWindow = Window (*)(GLFWwindow*);
    const auto getDisplay = reinterpret_cast<GetDisplay>(dlsym(RTLD_DEFAULT, "glfwGetX11Display"));
    const auto getWindow = reinterpret_cast<GetWindow>(dlsym(RTLD_DEFAULT, "glfwGetX11Window"));
    if (!getDisplay || !getWindow) return {};
    GlfwX11 x{getDisplay(), 0};
    if (x.display) x.window = getWindow(window);
    return x;
}

}  // namespace

bool x11ServerLacksDri3(GLFWwindow* window) {
    const GlfwX11 x = glfwX11(window);
    if (!x.display) return false;
    int opcode = 0, event = 0, error = 0;
    return !XQueryExtension(x.display, "DRI3", &opcode, &event, &error);
}

X11ImagePresenter::X11ImagePresenter(GLFWwindow* window, const Log& log, std::string plainBecause)
    : log_(&log) {
    const GlfwX11 x = glfwX11(window);
    if (!x.display || !x.window) throw Error("the window is not an X11 window");
    display_ = x.display;
    window_ = x.window;
    XWindowAttributes attributes{};
    if (!XGetWindowAttributes(display_, window_, &attributes))
        throw Error("XGetWindowAttributes failed for the window");
    const Visual* visual = attributes.visual;
    const bool blueLow =
        visual->red_mask == 0xff0000 && visual->green_mask == 0xff00 && visual->blue_mask == 0xff;
    const bool redLow =
        visual->red_mask == 0xff && visual->green_mask == 0xff00 && visual->blue_mask == 0xff0000;
    int formats = 0;
    int bitsPerPixel = 0;
    if (const X11Allocated<XPixmapFormatValues> list{XListPixmapFormats(display_, &formats)})
        for (int i = 0; i < formats; ++i)
            if (list.get()[i].depth == attributes.depth)
                bitsPerPixel = list.get()[i].bits_per_pixel;
    if (visual->c_class != TrueColor || !(blueLow || redLow) || bitsPerPixel != 32)
        throw Error("the window's visual (depth " + std::to_string(attributes.depth) + ", " +
                    std::to_string(bitsPerPixel) +
                    " bits per pixel) is not TrueColor with 8-bit channels in 32-bit pixels");
    visual_ = attributes.visual;
    depth_ = attributes.depth;
    redFirst_ = redLow;
    gc_ = X11Gc(XCreateGC(display_, window_, 0, nullptr), {display_});
    if (!gc_) throw Error("XCreateGC failed for the window");
    if (plainBecause.empty()) {
        try {
            shm_ = std::make_unique<X11ShmImages>(
                X11ShmImages::Target{DisplayString(display_), window_,
                                     XVisualIDFromVisual(attributes.visual), depth_, redFirst_});
        } catch (const Error& e) {
            plainBecause = e.what();
        }
    }
    log.info(shm_ ? "X11 images: MIT-SHM shared memory, two segments"
                  : "X11 images: XPutImage through the X connection (" + plainBecause + ")");
}

X11ImagePresenter::~X11ImagePresenter() = default;

void X11ImagePresenter::finish() {
    if (shm_) shm_->finish();
    XSync(display_, False);
}

void X11ImagePresenter::present(std::span<const uint8_t> rgba, uint32_t width, uint32_t height) {
    if (rgba.size() < size_t(width) * height * 4)
        throw Error("X11 presentation: the frame holds fewer pixels than its size");
    if (shm_) {
        try {
            shm_->put(rgba, width, height);
            return;
        } catch (const Error& e) {  // no segments for this size: XPutImage, the fallback
            shm_.reset();
            log_->info("X11 images: XPutImage through the X connection from now on (" +
                       std::string(e.what()) + ")");
        }
    }
    putPlain(rgba, width, height);
}

void X11ImagePresenter::putPlain(std::span<const uint8_t> rgba, uint32_t width, uint32_t height) {
    if (!image_ || uint32_t(image_->width) != width || uint32_t(image_->height) != height) {
        image_.reset();  // before its pixels go
        pixels_.assign(size_t(width) * height, 0);
        image_.reset(XCreateImage(display_, static_cast<Visual*>(visual_), depth_, ZPixmap, 0,
                                  reinterpret_cast<char*>(pixels_.data()), width, height, 32,
                                  int(width * 4)));
        if (!image_) throw Error("X11 presentation: XCreateImage failed");
        // The words below are in this machine's byte order; Xlib swaps them for a server of
        // the other order.
        image_->byte_order = std::endian::native == std::endian::little ? LSBFirst : MSBFirst;
    }
    toX11Pixels(rgba, width, height, redFirst_, pixels_.data());
    XPutImage(display_, window_, gc_.get(), image_.get(), 0, 0, 0, 0, width, height);
    XFlush(display_);
}

}  // namespace crystals
