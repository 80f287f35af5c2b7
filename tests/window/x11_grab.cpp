// Test helper: what an X11 window shows, read from the server, the way a screen grabber does.
// Usage: x11_grab WINDOW_ID OUT (decimal id, as xdotool prints). OUT gets the text line
// "WIDTH HEIGHT\n", then the pixels as RGBA bytes, rows top-down, alpha 255.
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <cstdio>
#include <vector>

#include "x11_tool.hpp"

namespace {

// The lowest bit of a channel mask, to shift the channel down to bit 0.
int shiftOf(unsigned long mask) {
    int shift = 0;
    while (mask && !(mask & 1)) {
        mask >>= 1;
        ++shift;
    }
    return shift;
}

}  // namespace

int main(int argc, char** argv) {
    const auto [display, window, status] =
        x11_tool::openWindow("x11_grab", "WINDOW_ID OUT", argc, argv, 2);
    if (!display) return status;
    XWindowAttributes attributes{};
    if (!XGetWindowAttributes(display, window, &attributes)) {
        std::fprintf(stderr, "x11_grab: no window %s\n", argv[1]);
        return 1;
    }
    const int w = attributes.width, h = attributes.height;
    XImage* image = XGetImage(display, window, 0, 0, w, h, AllPlanes, ZPixmap);
    if (!image) {
        std::fprintf(stderr, "x11_grab: XGetImage failed\n");
        return 1;
    }
    const Visual* v = attributes.visual;
    std::vector<unsigned char> rgba(size_t(w) * h * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const unsigned long p = XGetPixel(image, x, y);
            unsigned char* out = &rgba[(size_t(y) * w + x) * 4];
            out[0] = (p & v->red_mask) >> shiftOf(v->red_mask);
            out[1] = (p & v->green_mask) >> shiftOf(v->green_mask);
            out[2] = (p & v->blue_mask) >> shiftOf(v->blue_mask);
            out[3] = 255;
        }
    XDestroyImage(image);
    XCloseDisplay(display);
    FILE* file = std::fopen(argv[2], "wb");
    if (!file || std::fprintf(file, "%d %d\n", w, h) < 0 ||
        std::fwrite(rgba.data(), 1, rgba.size(), file) != rgba.size() || std::fclose(file) != 0) {
        std::fprintf(stderr, "x11_grab: cannot write %s\n", argv[2]);
        return 1;
    }
    return 0;
}
