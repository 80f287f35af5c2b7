// Values read from command-line text: trimmed, split, unsigned and float numbers, vectors and
// integer pairs. Each returns nullopt (or false) on text it does not accept; the callers say
// what was expected.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace crystals {

// Without leading and trailing spaces.
std::string_view trim(std::string_view text);
// Every part between separators, empty ones included.
std::vector<std::string_view> split(std::string_view text, char separator);

// Digits only (no sign, no space), within [min, max].
std::optional<uint64_t> toUnsigned(std::string_view text, uint64_t min, uint64_t max);
// A finite float, spaces and a leading '+' allowed.
std::optional<float> toFloat(std::string_view text);
// "X,Y,Z" of toFloat numbers.
std::optional<glm::vec3> toVec3(std::string_view text);
// "A" SEP "B", both integers (an optional '-', then digits) within [min, max].
bool toPair(std::string_view text, char separator, int min, int max, int& a, int& b);

}  // namespace crystals
