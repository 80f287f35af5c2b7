#include "glsl/preprocessor_tokens.hpp"

#include <cctype>

namespace glsl::detail {

std::string withoutComments(std::string_view source) {
    std::string spliced;
    for (size_t i = 0; i < source.size(); ++i) {
        if (source[i] == '\\' && i + 1 < source.size() && source[i + 1] == '\n') {
            ++i;
            continue;
        }
        spliced += source[i];
    }
    std::string out;
    for (size_t i = 0; i < spliced.size(); ++i) {
        if (spliced.compare(i, 2, "//") == 0) {
            while (i < spliced.size() && spliced[i] != '\n') ++i;
            if (i < spliced.size()) out += '\n';
        } else if (spliced.compare(i, 2, "/*") == 0) {
            const size_t end = spliced.find("*/", i + 2);
            i = end == std::string::npos ? spliced.size() : end + 1;
            out += ' ';
        } else {
            out += spliced[i];
        }
    }
    return out;
}

bool identifierChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

std::vector<std::string_view> tokens(std::string_view line) {
    std::vector<std::string_view> out;
    for (size_t i = 0; i < line.size();) {
        const char c = line[i];
        size_t end = i + 1;
        if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
            continue;
        }
        const bool number =
            std::isdigit(static_cast<unsigned char>(c)) ||
            (c == '.' && end < line.size() && std::isdigit(static_cast<unsigned char>(line[end])));
        if (number || identifierChar(c))
            while (end < line.size() && (identifierChar(line[end]) || (number && line[end] == '.')))
                ++end;
        out.push_back(line.substr(i, end - i));
        i = end;
    }
    return out;
}

}  // namespace glsl::detail
