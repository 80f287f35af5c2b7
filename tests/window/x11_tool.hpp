// What the X11 helper programs (x11_close, x11_grab, x11_resources) share: their arguments
// counted, the display of $DISPLAY opened and the window they act on read, each failure a line
// on stderr and an exit status.
#pragma once

#include <X11/Xlib.h>

#include <cstdio>
#include <cstdlib>

namespace x11_tool {

// The display for `tool`, run with `argc` arguments where `usage` names the `wanted` ones;
// nullptr with `status` set to the exit status when the count is wrong (2) or the display
// cannot be opened (1).
inline Display* openDisplay(const char* tool, const char* usage, int argc, int wanted,
                            int& status) {
    if (argc != wanted + 1) {
        std::fprintf(stderr, "usage: %s %s\n", tool, usage);
        status = 2;
        return nullptr;
    }
    Display* display = XOpenDisplay(nullptr);
    if (!display) {
        std::fprintf(stderr, "%s: cannot open the display\n", tool);
        status = 1;
    }
    return display;
}

struct ToolWindow {
    Display* display;  // nullptr: failed, the exit status in `status`
    Window window;     // argv[1]: decimal, as xdotool prints it (or 0x hexadecimal)
    int status;
};

// openDisplay() for a tool whose first argument is a window's id, and that window.
inline ToolWindow openWindow(const char* tool, const char* usage, int argc, char** argv,
                             int wanted) {
    ToolWindow w{nullptr, 0, 0};
    w.display = openDisplay(tool, usage, argc, wanted, w.status);
    if (w.display) w.window = std::strtoul(argv[1], nullptr, 0);
    return w;
}

}  // namespace x11_tool
