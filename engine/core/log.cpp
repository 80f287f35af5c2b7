// Log lines as "HH:MM:SS.mmm [level] message", local time, coloured by level (ANSI escapes)
// only when the stream is a terminal, so files and pipes get plain text.
#include "core/log.hpp"

#include <unistd.h>

#include <iterator>
#include <string>

#include "core/local_time.hpp"

namespace crystals {
namespace {

struct LevelStyle {
    const char* name;
    const char* colour;  // ANSI SGR sequence
};

// By level, Debug (0) to Critical (5): LogLevel's values are their indices.
constexpr LevelStyle kStyles[] = {
    {"debug", "\x1b[90m"},   {"info", "\x1b[36m"},  {"normal", "\x1b[0m"},
    {"warning", "\x1b[33m"}, {"error", "\x1b[31m"}, {"critical", "\x1b[1;41;97m"},
};
static_assert(std::size(kStyles) == static_cast<size_t>(LogLevel::Critical) + 1);

LevelStyle styleOf(LogLevel level) {
    const auto i = static_cast<size_t>(level);
    return i < std::size(kStyles) ? kStyles[i] : LevelStyle{"?", "\x1b[0m"};
}

std::string timeStamp() {
    const LocalTime now = localTimeNow();
    char text[16];
    std::snprintf(text, sizeof text, "%02d:%02d:%02d.%03d", now.fields.tm_hour, now.fields.tm_min,
                  now.fields.tm_sec, now.millis);
    return text;
}

}  // namespace

Log::Log(LogLevel threshold, std::FILE* out)
    : threshold_(threshold), out_(out), colour_(out != nullptr && isatty(fileno(out)) == 1) {}

void Log::write(LogLevel level, std::string_view message) const {
    if (!enabled(level) || out_ == nullptr) return;
    const LevelStyle style = styleOf(level);
    // One formatted buffer and one fwrite, so lines from several threads do not interleave.
    std::string line;
    line.reserve(message.size() + 40);
    if (colour_) line += style.colour;
    line += timeStamp();
    line += " [";
    line += style.name;
    line += "] ";
    line += message;
    if (colour_) line += "\x1b[0m";
    line += '\n';
    std::fwrite(line.data(), 1, line.size(), out_);
    std::fflush(out_);
}

}  // namespace crystals
