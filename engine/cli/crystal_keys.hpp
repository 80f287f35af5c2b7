// The crystals' keys (scene/scene.hpp) as the command line's texts name them.
#pragma once

#include <string>

namespace crystals {

// "F, G, H": every crystal's key, in kCrystals order.
std::string crystalKeyList();

}  // namespace crystals
