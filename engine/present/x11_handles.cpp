#include "present/x11_handles.hpp"

#include <X11/Xlib.h>
#include <X11/Xutil.h>

namespace crystals {

void X11DisplayCloser::operator()(_XDisplay* display) const {
    XCloseDisplay(display);
}

void X11Freer::operator()(void* data) const {
    XFree(data);
}

void X11ImageDestroyer::operator()(_XImage* image) const {
    image->data = nullptr;  // not Xlib's: XDestroyImage would free it
    XDestroyImage(image);
}

void X11GcFreer::operator()(_XGC* gc) const {
    XFreeGC(display, gc);
}

}  // namespace crystals
