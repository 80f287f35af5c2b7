// Levelled log lines on stderr, time-stamped and coloured by level when stderr is a terminal.
// Levels and their numbers are the original's -l option: 0 debug ... 5 critical.
#pragma once

#include <cstdio>
#include <string_view>

namespace crystals {

enum class LogLevel { Debug = 0, Normal = 1, Info = 2, Warning = 3, Error = 4, Critical = 5 };

class Log {
  public:
    explicit Log(LogLevel threshold = LogLevel::Normal, std::FILE* out = stderr);

    void write(LogLevel level, std::string_view message) const;
    void debug(std::string_view m) const { write(LogLevel::Debug, m); }
    void normal(std::string_view m) const { write(LogLevel::Normal, m); }
    void info(std::string_view m) const { write(LogLevel::Info, m); }
    void warning(std::string_view m) const { write(LogLevel::Warning, m); }
    void error(std::string_view m) const { write(LogLevel::Error, m); }

    bool enabled(LogLevel level) const { return level >= threshold_; }
    LogLevel threshold() const { return threshold_; }

  private:
    LogLevel threshold_;
    std::FILE* out_;
    bool colour_;
};

}  // namespace crystals
