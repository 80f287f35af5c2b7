// The post-processing effects baked into the executable, in the order --help lists them. The
// list is shaders/CMakeLists.txt's CRYSTALS_BUILTIN_EFFECTS, the one place that names them.
#pragma once

#include <span>

namespace crystals {

std::span<const char* const> builtinEffectNames();

}  // namespace crystals
