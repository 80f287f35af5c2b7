#include "present/x11_shm_images.hpp"

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>
#include <sys/ipc.h>
#include <sys/shm.h>
#include <sys/socket.h>

#include <bit>
#include <cerrno>

#include "core/errno_text.hpp"
#include "core/error.hpp"
#include "core/non_copyable.hpp"
#include "present/x11_pixels.hpp"

namespace crystals {
namespace {

// X errors of one connection caught between construction and end() (XShmAttach's, which
// Xlib's default handler would turn into an exit); other connections' go to the handler
// that was set before.
class ErrorTrap : NonMovable {
  public:
    explicit ErrorTrap(Display* display) {
        XSync(display, False);
        display_ = display;
        code_ = 0;
        previous_ = XSetErrorHandler(handler);
    }
    ~ErrorTrap() { end(); }
    // The first error's text, empty when none came.
    std::string end() {
        if (!display_) return {};
        XSync(display_, False);
        XSetErrorHandler(previous_);
        std::string text;
        if (code_) {
            char buffer[160] = {};
            XGetErrorText(display_, code_, buffer, sizeof buffer);
            text = std::string("X error ") + buffer;
        }
        display_ = nullptr;
        return text;
    }

  private:
    static int handler(Display* display, XErrorEvent* event) {
        if (display != display_) return previous_ ? previous_(display, event) : 0;
        if (!code_) code_ = event->error_code;
        return 0;
    }
    static inline Display* display_ = nullptr;
    static inline int code_ = 0;
    static inline XErrorHandler previous_ = nullptr;
};

// The segment's id, removed (IPC_RMID) when this goes: once the server has attached it, the
// kernel frees the memory when both sides detach, even if this process crashes.
class SegmentRemoval : NonMovable {
  public:
    explicit SegmentRemoval(int id) : id_(id) {}
    ~SegmentRemoval() { shmctl(id_, IPC_RMID, nullptr); }

  private:
    int id_;
};

// Our mapping of a segment: shmdt.
struct SegmentDetacher {
    void operator()(char* address) const { shmdt(address); }
};

// The server's mapping of a segment: XShmDetach on its connection.
struct ServerDetacher {
    Display* display = nullptr;
    void operator()(XShmSegmentInfo* info) const { XShmDetach(display, info); }
};

}  // namespace

// One shared-memory image, attached by the server; its id removed as soon as the server has
// attached it.
class X11ShmImages::Segment : NonMovable {
  public:
    // Throws crystals::Error naming the call that failed.
    Segment(Display* display, Visual* visual, int depth, uint32_t width, uint32_t height) {
        const size_t bytes = size_t(width) * height * 4;
        const int id = shmget(IPC_PRIVATE, bytes, IPC_CREAT | 0600);
        if (id < 0)
            throw Error("shmget of " + std::to_string(bytes) +
                        " bytes failed: " + errnoText(errno));
        {
            const SegmentRemoval removal(id);
            void* address = shmat(id, nullptr, 0);
            if (address == reinterpret_cast<void*>(-1))
                throw Error("shmat failed: " + errnoText(errno));
            mapping_.reset(static_cast<char*>(address));
            info_.shmid = id;
            info_.shmaddr = mapping_.get();
            info_.readOnly = True;  // the server only reads it
            ErrorTrap trap(display);
            const bool sent = XShmAttach(display, &info_);
            const std::string error = trap.end();
            if (!sent || !error.empty())
                throw Error("XShmAttach failed (" + (error.empty() ? "not sent" : error) +
                            "): the server cannot map this process's memory");
            attachment_ = std::unique_ptr<XShmSegmentInfo, ServerDetacher>(&info_, {display});
        }
        image_.reset(
            XShmCreateImage(display, visual, depth, ZPixmap, info_.shmaddr, &info_, width, height));
        if (!image_ || image_->bits_per_pixel != 32 ||
            size_t(image_->bytes_per_line) != size_t(width) * 4)
            throw Error("XShmCreateImage gave no image of 32-bit pixels in unpadded rows");
    }

    XImage* image() const { return image_.get(); }
    ShmSeg id() const { return info_.shmseg; }
    bool busy = false;  // put, its ShmCompletion not yet received

  private:
    // Freed in the reverse order: the image, the server's mapping, ours.
    XShmSegmentInfo info_{};
    std::unique_ptr<char, SegmentDetacher> mapping_;
    std::unique_ptr<XShmSegmentInfo, ServerDetacher> attachment_;
    X11Image image_;
};

X11ShmImages::X11ShmImages(const Target& target)
    : display_(XOpenDisplay(target.displayName)), target_(target) {
    if (!display_)
        throw Error(
            std::string("XOpenDisplay failed: cannot open a second connection to display ") +
            target.displayName);
    Display* d = display_.get();
    if (!XShmQueryExtension(d)) throw Error("the X server has no MIT-SHM extension");
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    if (getsockname(ConnectionNumber(d), reinterpret_cast<sockaddr*>(&address), &length) != 0 ||
        address.ss_family != AF_UNIX)
        throw Error("the X server is not reached through a local socket (a remote display)");
    if ((ImageByteOrder(d) == LSBFirst) != (std::endian::native == std::endian::little))
        throw Error("the X server's byte order is not this machine's");
    XVisualInfo wanted{};
    wanted.visualid = target.visualId;
    int count = 0;
    const X11Allocated<XVisualInfo> found(XGetVisualInfo(d, VisualIDMask, &wanted, &count));
    if (!found) throw Error("XGetVisualInfo found no window's visual through a second connection");
    visual_ = found->visual;
    { const Segment probe(d, static_cast<Visual*>(visual_), target.depth, 1, 1); }  // dropped
    completionEvent_ = XShmGetEventBase(d) + ShmCompletion;
    XGCValues values{};
    values.graphics_exposures = False;
    gc_ = X11Gc(XCreateGC(d, target.window, GCGraphicsExposures, &values), {d});
    if (!gc_) throw Error("XCreateGC failed for the window");
}

X11ShmImages::~X11ShmImages() {
    finish();
    for (auto& segment : segments_) segment.reset();
    gc_.reset();
    XSync(display_.get(), False);  // the detaches done before the connection closes
}

void X11ShmImages::waitFor(const Segment& segment) {
    while (segment.busy) {
        XEvent event;
        XNextEvent(display_.get(), &event);
        if (event.type != completionEvent_) continue;
        const auto& done = reinterpret_cast<const XShmCompletionEvent&>(event);
        for (auto& s : segments_)
            if (s && s->id() == done.shmseg) s->busy = false;
    }
}

void X11ShmImages::finish() {
    for (const auto& segment : segments_)
        if (segment) waitFor(*segment);
}

void X11ShmImages::makeSegments(uint32_t width, uint32_t height) {
    finish();
    for (auto& segment : segments_) segment.reset();
    try {
        for (auto& segment : segments_)
            segment = std::make_unique<Segment>(display_.get(), static_cast<Visual*>(visual_),
                                                target_.depth, width, height);
    } catch (const Error&) {
        for (auto& segment : segments_) segment.reset();
        throw;
    }
    next_ = 0;
}

void X11ShmImages::put(std::span<const uint8_t> rgba, uint32_t width, uint32_t height) {
    const XImage* current = segments_[0] ? segments_[0]->image() : nullptr;
    if (!current || uint32_t(current->width) != width || uint32_t(current->height) != height)
        makeSegments(width, height);
    Segment& segment = *segments_[next_];
    next_ = (next_ + 1) % segments_.size();
    waitFor(segment);
    toX11Pixels(rgba, width, height, target_.redFirst,
                reinterpret_cast<uint32_t*>(segment.image()->data));
    XShmPutImage(display_.get(), target_.window, gc_.get(), segment.image(), 0, 0, 0, 0, width,
                 height, True);
    segment.busy = true;
    XFlush(display_.get());
}

}  // namespace crystals
