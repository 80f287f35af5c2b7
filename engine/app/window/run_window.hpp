// The desktop demo: the headless renderer's scene presented in a GLFW window, driven by
// keyboard, mouse and gamepad (app/input/input.hpp), or by a --script of input by frame.
#pragma once

#include "cli/options.hpp"

namespace crystals {

class Log;
namespace vk {
struct ValidationReport;
}

// Throws NoWindowError (window/window.hpp) when no window can be opened: exit code 4.
int runWindow(const Options& options, const Log& log, vk::ValidationReport& report);

}  // namespace crystals
