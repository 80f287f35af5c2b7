// Test helper: sets the X resources of the display in $DISPLAY (the RESOURCE_MANAGER property
// of the first screen's root window, where `xrdb` keeps them and Xlib, hence GLFW, reads them
// when a client connects), e.g. "Xft.dpi: 192" for a content scale of 2.
// Usage: x11_resources RESOURCES.
#include <X11/Xatom.h>
#include <X11/Xlib.h>

#include <cstdio>
#include <cstring>

#include "x11_tool.hpp"

int main(int argc, char** argv) {
    int status = 0;
    Display* display = x11_tool::openDisplay("x11_resources", "RESOURCES", argc, 1, status);
    if (!display) return status;
    const char* resources = argv[1];
    XChangeProperty(display, RootWindow(display, 0), XA_RESOURCE_MANAGER, XA_STRING, 8,
                    PropModeReplace, reinterpret_cast<const unsigned char*>(resources),
                    int(std::strlen(resources)));
    XSync(display, False);
    XCloseDisplay(display);
    return 0;
}
