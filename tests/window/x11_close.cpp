// Test helper: asks an X11 window to close the way a window manager's close button does, with
// a WM_DELETE_WINDOW client message. Usage: x11_close WINDOW_ID (decimal, as xdotool prints).
#include <X11/Xlib.h>

#include <cstdio>

#include "x11_tool.hpp"

int main(int argc, char** argv) {
    const auto [display, window, status] =
        x11_tool::openWindow("x11_close", "WINDOW_ID", argc, argv, 1);
    if (!display) return status;
    XEvent event{};
    event.xclient.type = ClientMessage;
    event.xclient.window = window;
    event.xclient.message_type = XInternAtom(display, "WM_PROTOCOLS", False);
    event.xclient.format = 32;
    event.xclient.data.l[0] = static_cast<long>(XInternAtom(display, "WM_DELETE_WINDOW", False));
    event.xclient.data.l[1] = CurrentTime;
    const Status sent = XSendEvent(display, window, False, NoEventMask, &event);
    XSync(display, False);
    XCloseDisplay(display);
    return sent ? 0 : 1;
}
