// The error of a bad command line: exit code 2, and a message that names the option as the
// user spelled it and what it expected.
#pragma once

#include <string>
#include <string_view>

#include "core/command_line.hpp"  // UsageError, every program's

namespace crystals {

// Throws `OPTION: expected EXPECTED, got "GOT"`.
[[noreturn]] void failExpected(const std::string& option, std::string_view expected,
                               std::string_view got);

}  // namespace crystals
