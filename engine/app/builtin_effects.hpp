// The post-processing effects built into the program.
#pragma once

#include <span>

namespace crystals {

// The built-in post-processing effects, in the order --help lists them.
std::span<const char* const> builtinEffectNames();

}  // namespace crystals
