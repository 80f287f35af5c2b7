// Presentation without a swapchain, for CPU devices on X servers without DRI3 (Xvfb, Xvnc,
// remote displays). There Mesa's software swapchain (22.3) sends each frame to the server as
// a single PutImage request of the whole image, and the server takes multi-megabyte requests
// slowly: it grows its input buffer for each one (measured under Xvfb: 13 ms of server time per
// 1280x720 frame, against 0.8 ms for the same pixels in requests of 256 KiB). Here the frame
// is read back (a CPU device renders into host memory anyway), converted to the window's pixel
// layout and put: in MIT-SHM shared memory where the server offers it (x11_shm_images.hpp),
// else with XPutImage, which Xlib splits into requests of the server's basic size. Such servers
// have no vertical sync for CPU devices: neither path waits for a refresh.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/non_copyable.hpp"
#include "present/x11_handles.hpp"

struct GLFWwindow;

namespace crystals {

class Log;
class X11ShmImages;

// True when the window is on an X server that has no DRI3 (where Mesa's software swapchain
// puts whole frames); false on other X servers and other window systems.
bool x11ServerLacksDri3(GLFWwindow* window);

class X11ImagePresenter : NonMovable {
  public:
    // Throws crystals::Error saying why when the window is not an X11 window or its visual is
    // not TrueColor with 8-bit channels in 32-bit pixels. Puts through shared memory unless
    // `plainBecause` is not empty (then with XPutImage, for that reason) or the server cannot
    // (X11ShmImages' error, caught: XPutImage is the documented fallback); says which at info
    // level in `log` (kept: said again if shared memory fails later, when XPutImage takes over).
    X11ImagePresenter(GLFWwindow* window, const Log& log, std::string plainBecause = {});
    ~X11ImagePresenter();

    // Puts one frame of width x height RGBA pixels, rows bottom-up (GL order; see
    // render/gl_conventions.hpp), at the window's top left; returns once it is sent.
    void present(std::span<const uint8_t> rgba, uint32_t width, uint32_t height);
    // Waits until the server has drawn every frame put.
    void finish();
    // Whether frames go through MIT-SHM shared memory (else XPutImage).
    bool sharedMemory() const { return shm_ != nullptr; }

  private:
    void putPlain(std::span<const uint8_t> rgba, uint32_t width, uint32_t height);

    const Log* log_;
    _XDisplay* display_ = nullptr;  // GLFW's connection: not ours to close
    unsigned long window_ = 0;
    X11Gc gc_;
    void* visual_ = nullptr;
    int depth_ = 0;
    bool redFirst_ = false;         // the visual's red is the lowest byte (else blue, the usual)
    X11Image image_;                // its pixels are pixels_
    std::vector<uint32_t> pixels_;  // image_'s rows, top-down
    std::unique_ptr<X11ShmImages> shm_;  // null: XPutImage
};

}  // namespace crystals
