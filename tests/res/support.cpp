// Test helpers: file I/O, child processes.
#include "support.hpp"

#include <fstream>
#include <random>
#include <stdexcept>

#include "support/process.hpp"

namespace restest {

std::vector<std::byte> bytesOf(std::string_view s) {
    const auto* p = reinterpret_cast<const std::byte*>(s.data());
    return {p, p + s.size()};
}

std::vector<std::byte> readFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + p.string());
    std::vector<char> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto* b = reinterpret_cast<const std::byte*>(data.data());
    return {b, b + data.size()};
}

void writeFile(const std::filesystem::path& p, std::span<const std::byte> data) {
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data.data()),
              static_cast<std::streamsize>(data.size()));
    if (!out) throw std::runtime_error("cannot write " + p.string());
}

void writeFile(const std::filesystem::path& p, std::string_view text) {
    writeFile(p, bytesOf(text));
}

std::vector<std::byte> randomBytes(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::vector<std::byte> v(n);
    for (auto& b : v) b = std::byte(rng() & 0xFF);
    return v;
}

RunResult run(const std::vector<std::string>& argv,
              const std::optional<std::filesystem::path>& cwd) {
    const auto c = crystals::test::capture(argv, {.cwd = cwd.value_or(std::filesystem::path())});
    return {c.status, c.out, c.err};
}

}  // namespace restest
