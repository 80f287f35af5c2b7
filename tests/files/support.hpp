// Small helpers of the files layer's tests: whole files, a folder's names, a child process.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "files/error.hpp"

namespace filestest {

// The bytes of `s`, as Output::write takes them.
inline std::span<const std::byte> bytes(const std::string& s) {
    return std::as_bytes(std::span(s.data(), s.size()));
}
std::string readAll(const std::filesystem::path& path);
void writeAll(const std::filesystem::path& path, const std::string& text);
// The names in `folder`, sorted (a leftover temporary shows here).
std::vector<std::string> namesIn(const std::filesystem::path& folder);
// Runs `body` in a forked child; its exit status (0 when body returned), -1 if it was killed.
int inChild(const std::function<int()>& body);

// The message of the files::Error `f` throws, or "" when it throws none.
template <typename F>
std::string failure(F&& f) {
    try {
        f();
    } catch (const files::Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace filestest
