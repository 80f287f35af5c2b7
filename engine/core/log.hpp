// Levelled log lines on stderr, time-stamped and coloured by level when stderr is a terminal.
// Levels by severity, their numbers those of the -l option, which shows its level and the
// more severe ones (a lower -l shows more): 0 debug, 1 info (details: the device, reloads,
// the window's changes), 2 normal (results: files written, the closing line), 3 warning,
// 4 error, 5 critical. The default, 1, shows all but debug.
#pragma once

#include <cstdio>
#include <string_view>

namespace crystals {

enum class LogLevel { Debug = 0, Info = 1, Normal = 2, Warning = 3, Error = 4, Critical = 5 };

class Log {
  public:
    explicit Log(LogLevel threshold = LogLevel::Info, std::FILE* out = stderr);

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
