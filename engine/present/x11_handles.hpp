// Owners of the X11 handles the X11 images hold (x11_image_present, x11_shm_images): each one
// freed by its own call when its owner goes, never by hand. Declared without Xlib's headers (so
// that its macros stay out of the engine); the deleters are in x11_handles.cpp.
#pragma once

#include <memory>

struct _XDisplay;
struct _XGC;
struct _XImage;

namespace crystals {

// A connection of our own: XCloseDisplay.
struct X11DisplayCloser {
    void operator()(_XDisplay* display) const;
};
using X11Display = std::unique_ptr<_XDisplay, X11DisplayCloser>;

// What Xlib allocated for us (XGetVisualInfo, XListPixmapFormats): XFree.
struct X11Freer {
    void operator()(void* data) const;
};
template <class T>
using X11Allocated = std::unique_ptr<T, X11Freer>;

// An XImage whose pixels another owner holds (a vector, a shared-memory segment): its data
// pointer is dropped first, then XDestroyImage frees the structure alone.
struct X11ImageDestroyer {
    void operator()(_XImage* image) const;
};
using X11Image = std::unique_ptr<_XImage, X11ImageDestroyer>;

// A graphics context of a connection: XFreeGC on that connection.
struct X11GcFreer {
    _XDisplay* display = nullptr;
    void operator()(_XGC* gc) const;
};
using X11Gc = std::unique_ptr<_XGC, X11GcFreer>;

}  // namespace crystals
