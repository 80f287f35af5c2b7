// Counting in a program's output: how often a line or a word was written.
#pragma once

#include <cstddef>
#include <string>

namespace crystals::test {

// How many places in `text` `what` starts at (overlapping matches each count).
inline size_t occurrences(const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

}  // namespace crystals::test
