// --progress PERIOD, and the CRYSTALS_PROGRESS variable that asks for the same from a job
// script without changing its command line: progress as lines for logs, one per PERIOD of
// seconds ("10s", "0.5s") or of frames ("50f"). app/headless/progress.hpp writes them.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace crystals {

struct Options;

inline constexpr const char* kProgressVariable = "CRYSTALS_PROGRESS";
// A bound that keeps a period in range of the clock's arithmetic: a day.
inline constexpr double kMaxProgressSeconds = 86400.0;

struct ProgressPeriod {
    enum class Unit { Seconds, Frames };
    Unit unit = Unit::Frames;
    double seconds = 0.0;  // Unit::Seconds: in (0, kMaxProgressSeconds]
    uint32_t frames = 0;   // Unit::Frames: >= 1
};

// "10s" or "50f"; anything else (a bare number, 0, a negative, not a number) throws a
// UsageError that names `name` (the option as spelled, or the variable) and what it expected.
ProgressPeriod parseProgressPeriod(std::string_view value, const std::string& name);

// The option table's parse function of --progress.
void parseProgress(Options& o, std::string_view value, const std::string& name);

// Whether the variable is read for the run `o` asks for: a headless or --benchmark run (not
// --export-assets, --list-gpus, --help, --version, which go first) whose command line has no
// --progress (the option wins). The window shows its own frames/s and ignores it.
bool progressVariableApplies(const Options& o);

// The variable's `value` (nullptr or empty: unset) for a run it applies to (above); any other
// run does not look at it, a bad value included. A bad value throws a UsageError naming the
// variable.
void applyProgressVariable(Options& o, const char* value);

}  // namespace crystals
