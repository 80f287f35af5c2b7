#include "cli/usage_error.hpp"

namespace crystals {

void failExpected(const std::string& option, std::string_view expected, std::string_view got) {
    std::string message = option + ": expected ";
    message += expected;
    message += ", got \"";
    message += got;
    message += '"';
    throw UsageError(message);
}

}  // namespace crystals
