// The key names of the window's --script language (app/input/input.hpp maps them to GLFW keys).
#pragma once

#include <span>

namespace crystals {

// A..Z, 0..9, Escape, F11, F12, Up, Down, Left, Right, Space, Enter, Tab.
std::span<const char* const> scriptKeyNames();

}  // namespace crystals
