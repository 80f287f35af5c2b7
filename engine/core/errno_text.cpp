#include "core/errno_text.hpp"

#include <cstring>

namespace crystals {

std::string errnoText(int err) {
    return std::strerror(err);
}

}  // namespace crystals
