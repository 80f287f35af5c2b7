// The one exception type of the engine: a message that already names the file, option or
// Vulkan call at fault. main() prints it and exits non-zero.
#pragma once

#include <stdexcept>
#include <string>

namespace crystals {

class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace crystals
