#include "cli/text_values.hpp"

#include <charconv>
#include <cmath>

namespace crystals {

std::string_view trim(std::string_view text) {
    while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
    while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
    return text;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> parts;
    size_t begin = 0;
    while (true) {
        const size_t end = text.find(separator, begin);
        parts.push_back(text.substr(begin, end == std::string_view::npos ? end : end - begin));
        if (end == std::string_view::npos) return parts;
        begin = end + 1;
    }
}

std::optional<uint64_t> toUnsigned(std::string_view text, uint64_t min, uint64_t max) {
    if (text.empty() || text.size() > 19) return std::nullopt;
    uint64_t value = 0;
    for (const char c : text) {
        if (c < '0' || c > '9') return std::nullopt;
        value = value * 10 + static_cast<uint64_t>(c - '0');
    }
    if (value < min || value > max) return std::nullopt;
    return value;
}

std::optional<float> toFloat(std::string_view text) {
    text = trim(text);
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    float value = 0.0f;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
        !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

std::optional<glm::vec3> toVec3(std::string_view text) {
    const auto parts = split(text, ',');
    if (parts.size() != 3) return std::nullopt;
    glm::vec3 v{};
    for (int i = 0; i < 3; ++i) {
        const auto c = toFloat(parts[static_cast<size_t>(i)]);
        if (!c) return std::nullopt;
        v[i] = *c;
    }
    return v;
}

bool toPair(std::string_view text, char separator, int min, int max, int& a, int& b) {
    const size_t at = text.find(separator);
    if (at == std::string_view::npos) return false;
    auto number = [&](std::string_view t, int& out) {
        const bool negative = !t.empty() && t.front() == '-';
        const auto magnitude = toUnsigned(negative ? t.substr(1) : t, 0, 1u << 20);
        if (!magnitude) return false;
        out = negative ? -static_cast<int>(*magnitude) : static_cast<int>(*magnitude);
        return out >= min && out <= max;
    };
    return number(text.substr(0, at), a) && number(text.substr(at + 1), b);
}

}  // namespace crystals
