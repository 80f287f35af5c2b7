#include "res/entry_name.hpp"

namespace res {

std::string entryNameProblem(std::string_view name) {
    if (name.empty()) return {};
    if (name.front() == '/') return "an absolute name";
    if (name.back() == '/') return "a name ending in '/' (a folder, not a file)";
    for (std::size_t begin = 0; begin <= name.size();) {
        std::size_t end = name.find('/', begin);
        if (end == std::string_view::npos) end = name.size();
        if (name.substr(begin, end - begin) == "..") return "a name with a \"..\" component";
        begin = end + 1;
    }
    return {};
}

std::string programNameProblem(std::string_view name) {
    const auto allowed = [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               c == '_' || c == '-' || c == '.';
    };
    bool valid = !name.empty();
    for (char c : name) valid = valid && allowed(c);
    if (valid) return {};
    return "expected letters, digits, '_', '-' or '.', got \"" + std::string(name) + '"';
}

}  // namespace res
