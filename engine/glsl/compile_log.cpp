#include "glsl/compile_log.hpp"

#include <cctype>
#include <optional>

#include "glsl/program.hpp"

namespace glsl {

namespace {

std::string lines(const std::vector<std::string>& errors) {
    std::string what;
    for (const std::string& e : errors) {
        if (!what.empty()) what += '\n';
        what += e;
    }
    return what;
}

}  // namespace

CompileError::CompileError(const std::vector<std::string>& errors)
    : std::runtime_error(lines(errors)) {}

namespace detail {
namespace {

bool isSpace(char c) {
    return std::isspace(static_cast<unsigned char>(c));
}
bool isDigit(char c) {
    return std::isdigit(static_cast<unsigned char>(c));
}

struct Prefix {
    std::string_view text;
    std::string_view kind;  // written before the message; empty for a plain error
    bool error;
};
constexpr Prefix kPrefixes[] = {
    {"ERROR: ", "", true},
    {"INTERNAL ERROR: ", "INTERNAL ERROR:", true},
    {"UNIMPLEMENTED: ", "UNIMPLEMENTED:", true},
    {"WARNING: ", "warning:", false},
};

struct Located {
    std::string_view line, text;
};

// "STRING:LINE: text", with STRING the source string index.
std::optional<Located> located(std::string_view message) {
    size_t i = 0;
    while (i < message.size() && isDigit(message[i])) ++i;
    if (i == 0 || i >= message.size() || message[i] != ':') return {};
    size_t j = i + 1;
    while (j < message.size() && isDigit(message[j])) ++j;
    if (j == i + 1 || j >= message.size() || message[j] != ':') return {};
    std::string_view text = message.substr(j + 1);
    while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
    return Located{message.substr(i + 1, j - i - 1), text};
}

}  // namespace

void collectLog(std::string_view log, const std::string& path, Messages& out) {
    std::vector<std::string>* last = nullptr;
    size_t start = 0;
    while (start < log.size()) {
        size_t end = log.find('\n', start);
        if (end == std::string_view::npos) end = log.size();
        std::string_view line = log.substr(start, end - start);
        start = end + 1;
        while (!line.empty() && isSpace(line.back())) line.remove_suffix(1);
        if (line.empty()) continue;

        const Prefix* prefix = nullptr;
        for (const Prefix& p : kPrefixes)
            if (line.substr(0, p.text.size()) == p.text) prefix = &p;
        if (!prefix) {
            // A continuation of the previous message (or a stray line).
            if (last && !last->empty()) {
                while (!line.empty() && isSpace(line.front())) line.remove_prefix(1);
                last->back() += ' ';
                last->back() += line;
            } else {
                out.errors.push_back(path + ": " + std::string(line));
                last = &out.errors;
            }
            continue;
        }
        line.remove_prefix(prefix->text.size());
        // "N compilation errors.  No code generated." and the like.
        if (line.find("compilation errors.") != std::string_view::npos ||
            line.find("compilation warnings.") != std::string_view::npos)
            continue;

        std::string message = path;
        std::string_view text = line;
        if (const std::optional<Located> at = located(line)) {
            message += ':';
            message += at->line;
            text = at->text;
        }
        message += ": ";
        if (!prefix->kind.empty()) {
            message += prefix->kind;
            message += ' ';
        }
        message += text;
        last = prefix->error ? &out.errors : &out.warnings;
        last->push_back(std::move(message));
    }
}

void throwUnless(bool ok, const Messages& messages, const std::string& fallback) {
    if (ok) return;
    if (messages.errors.empty()) throw CompileError(fallback);
    throw CompileError(messages.errors);
}

}  // namespace detail
}  // namespace glsl
