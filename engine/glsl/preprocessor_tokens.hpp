// The preprocessor's view of a source, as the expansion bound needs it: lines spliced, comments
// gone, and each line cut into tokens.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace glsl::detail {

// Lines spliced at a backslash, comments replaced by a space, as the preprocessor sees them.
std::string withoutComments(std::string_view source);

bool identifierChar(char c);

// Identifiers, numbers and single punctuation characters of one line.
std::vector<std::string_view> tokens(std::string_view line);

}  // namespace glsl::detail
