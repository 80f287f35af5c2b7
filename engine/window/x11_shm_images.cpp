#include "window/x11_shm_images.hpp"

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>
#include <sys/ipc.h>
#include <sys/shm.h>
#include <sys/socket.h>

#include <bit>
#include <cerrno>

#include "core/errno_text.hpp"
#include "window/x11_pixels.hpp"

namespace crystals {
namespace {

// X errors of one connection caught between construction and end() (XShmAttach's, which
// Xlib's default handler would turn into an exit); other connections' go to the handler
// that was set before.
class ErrorTrap {
  public:
    explicit ErrorTrap(Display* display) {
        XSync(display, False);
        display_ = display;
        code_ = 0;
        previous_ = XSetErrorHandler(handler);
    }
    ~ErrorTrap() { end(); }
    ErrorTrap(const ErrorTrap&) = delete;
    ErrorTrap& operator=(const ErrorTrap&) = delete;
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

}  // namespace

// One shared-memory image, attached by the server. Removed (IPC_RMID) as soon as the server
// has attached it: the kernel frees it once both sides detach, even if this process crashes.
class X11ShmImages::Segment {
  public:
    static std::unique_ptr<Segment> make(Display* display, Visual* visual, int depth,
                                         uint32_t width, uint32_t height, std::string& whyNot) {
        const size_t bytes = size_t(width) * height * 4;
        const int id = shmget(IPC_PRIVATE, bytes, IPC_CREAT | 0600);
        if (id < 0) {
            whyNot = "shmget of " + std::to_string(bytes) + " bytes failed: " + errnoText(errno);
            return nullptr;
        }
        auto segment = std::unique_ptr<Segment>(new Segment(display));
        void* address = shmat(id, nullptr, 0);
        if (address == reinterpret_cast<void*>(-1)) {
            whyNot = "shmat failed: " + errnoText(errno);
            shmctl(id, IPC_RMID, nullptr);
            return nullptr;
        }
        segment->info_.shmid = id;
        segment->info_.shmaddr = static_cast<char*>(address);
        segment->info_.readOnly = True;  // the server only reads it
        ErrorTrap trap(display);
        const bool sent = XShmAttach(display, &segment->info_);
        const std::string error = trap.end();
        shmctl(id, IPC_RMID, nullptr);
        if (!sent || !error.empty()) {
            whyNot = "XShmAttach failed (" + (error.empty() ? "not sent" : error) +
                     "): the server cannot map this process's memory";
            return nullptr;
        }
        segment->attached_ = true;
        segment->image_ = XShmCreateImage(display, visual, depth, ZPixmap, segment->info_.shmaddr,
                                          &segment->info_, width, height);
        if (!segment->image_ || segment->image_->bits_per_pixel != 32 ||
            size_t(segment->image_->bytes_per_line) != size_t(width) * 4) {
            whyNot = "XShmCreateImage gave no image of 32-bit pixels in unpadded rows";
            return nullptr;
        }
        return segment;
    }
    ~Segment() {
        if (image_) {
            image_->data = nullptr;  // the segment's memory, not Xlib's
            XDestroyImage(image_);
        }
        if (attached_) XShmDetach(display_, &info_);
        if (info_.shmaddr) shmdt(info_.shmaddr);
    }
    Segment(const Segment&) = delete;
    Segment& operator=(const Segment&) = delete;

    XImage* image() const { return image_; }
    ShmSeg id() const { return info_.shmseg; }
    bool busy = false;  // put, its ShmCompletion not yet received

  private:
    explicit Segment(Display* display) : display_(display) {}
    Display* display_;
    XShmSegmentInfo info_{};
    bool attached_ = false;
    XImage* image_ = nullptr;
};

void X11ShmImages::DisplayCloser::operator()(_XDisplay* display) const {
    XCloseDisplay(display);
}

std::unique_ptr<X11ShmImages> X11ShmImages::open(const Target& target, std::string& whyNot) {
    std::unique_ptr<_XDisplay, DisplayCloser> display(XOpenDisplay(target.displayName));
    if (!display) {
        whyNot = std::string("cannot open a second connection to display ") + target.displayName;
        return nullptr;
    }
    Display* d = display.get();
    if (!XShmQueryExtension(d)) {
        whyNot = "the X server has no MIT-SHM extension";
        return nullptr;
    }
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    if (getsockname(ConnectionNumber(d), reinterpret_cast<sockaddr*>(&address), &length) != 0 ||
        address.ss_family != AF_UNIX) {
        whyNot = "the X server is not reached through a local socket (a remote display)";
        return nullptr;
    }
    if ((ImageByteOrder(d) == LSBFirst) != (std::endian::native == std::endian::little)) {
        whyNot = "the X server's byte order is not this machine's";
        return nullptr;
    }
    XVisualInfo wanted{};
    wanted.visualid = target.visualId;
    int count = 0;
    XVisualInfo* found = XGetVisualInfo(d, VisualIDMask, &wanted, &count);
    if (!found) {
        whyNot = "the window's visual is not found through a second connection";
        return nullptr;
    }
    Visual* visual = found->visual;
    XFree(found);
    if (!Segment::make(d, visual, target.depth, 1, 1, whyNot)) return nullptr;
    const int completion = XShmGetEventBase(d) + ShmCompletion;
    return std::unique_ptr<X11ShmImages>(
        new X11ShmImages(display.release(), target, visual, completion));
}

X11ShmImages::X11ShmImages(_XDisplay* display, const Target& target, void* visual,
                           int completionEvent)
    : display_(display), target_(target), visual_(visual), completionEvent_(completionEvent) {
    XGCValues values{};
    values.graphics_exposures = False;
    gc_ = XCreateGC(display, target.window, GCGraphicsExposures, &values);
}

X11ShmImages::~X11ShmImages() {
    finish();
    for (auto& segment : segments_) segment.reset();
    XFreeGC(display_.get(), gc_);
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

bool X11ShmImages::makeSegments(uint32_t width, uint32_t height, std::string& whyNot) {
    finish();
    for (auto& segment : segments_) segment.reset();
    for (auto& segment : segments_) {
        segment = Segment::make(display_.get(), static_cast<Visual*>(visual_), target_.depth, width,
                                height, whyNot);
        if (!segment) {
            for (auto& s : segments_) s.reset();
            return false;
        }
    }
    next_ = 0;
    return true;
}

bool X11ShmImages::put(std::span<const uint8_t> rgba, uint32_t width, uint32_t height,
                       std::string& whyNot) {
    const XImage* current = segments_[0] ? segments_[0]->image() : nullptr;
    if (!current || uint32_t(current->width) != width || uint32_t(current->height) != height)
        if (!makeSegments(width, height, whyNot)) return false;
    Segment& segment = *segments_[next_];
    next_ = (next_ + 1) % segments_.size();
    waitFor(segment);
    toX11Pixels(rgba, width, height, target_.redFirst,
                reinterpret_cast<uint32_t*>(segment.image()->data));
    XShmPutImage(display_.get(), target_.window, gc_, segment.image(), 0, 0, 0, 0, width, height,
                 True);
    segment.busy = true;
    XFlush(display_.get());
    return true;
}

}  // namespace crystals
