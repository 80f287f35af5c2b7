// The text of an errno value, for every layer's messages ("cannot stat: Permission denied").
#pragma once

#include <string>

namespace crystals {

// strerror's text for `err`.
std::string errnoText(int err);

}  // namespace crystals
