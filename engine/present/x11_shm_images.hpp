// X11 images in MIT-SHM shared memory (present/x11_image_present.hpp's fast path): the server
// copies each frame from a segment both processes map, instead of reading 3.6 MB (1280x720)
// from the socket. Two segments, so that the next frame is converted into one while the
// server may still read the other; a segment is written again only after the server's
// ShmCompletion event for its last put. The puts go through a connection of this class's own,
// so that GLFW's event loop (which drains its connection's queue) never takes those events.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "core/non_copyable.hpp"
#include "present/x11_handles.hpp"

namespace crystals {

class X11ShmImages : NonMovable {
  public:
    struct Target {
        const char* displayName;  // DisplayString of the window's connection
        unsigned long window;
        unsigned long visualId;
        int depth;
        bool redFirst;  // the visual's red is the lowest byte
    };
    // Shared-memory images for `target`. Throws crystals::Error naming what is missing or the
    // call that failed: no MIT-SHM, a display not reached through a local socket, XOpenDisplay,
    // shmget, shmat or XShmAttach (a one-pixel segment is attached and dropped to find out).
    explicit X11ShmImages(const Target& target);
    ~X11ShmImages();

    // Converts and puts one frame (present/x11_pixels.hpp). Throws crystals::Error, naming the
    // call, when new segments for a new size cannot be made (none is then held).
    void put(std::span<const uint8_t> rgba, uint32_t width, uint32_t height);
    // Waits until the server has finished every put.
    void finish();

  private:
    class Segment;
    void makeSegments(uint32_t width, uint32_t height);
    void waitFor(const Segment& segment);

    X11Display display_;  // before the segments and the GC: outlives them
    Target target_;
    void* visual_ = nullptr;  // our connection's Visual of target_.visualId
    int completionEvent_ = 0;
    X11Gc gc_;
    std::array<std::unique_ptr<Segment>, 2> segments_;
    uint32_t next_ = 0;
};

}  // namespace crystals
