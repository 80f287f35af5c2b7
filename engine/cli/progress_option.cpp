#include "cli/progress_option.hpp"

#include <limits>

#include "cli/options.hpp"
#include "cli/text_values.hpp"
#include "cli/usage_error.hpp"

namespace crystals {

ProgressPeriod parseProgressPeriod(std::string_view value, const std::string& name) {
    const std::string_view number = value.empty() ? value : value.substr(0, value.size() - 1);
    const char unit = value.empty() ? '\0' : value.back();
    if (unit == 's') {
        const auto seconds = toFloat(number);
        if (seconds && *seconds > 0.0f && *seconds <= kMaxProgressSeconds)
            return {.unit = ProgressPeriod::Unit::Seconds, .seconds = double(*seconds)};
    } else if (unit == 'f') {
        if (const auto frames = toUnsigned(number, 1, std::numeric_limits<uint32_t>::max()))
            return {.unit = ProgressPeriod::Unit::Frames, .frames = uint32_t(*frames)};
    }
    failExpected(name,
                 "a period: seconds as 10s or 0.5s (more than 0, at most 86400) or frames as "
                 "50f (an integer >= 1)",
                 value);
}

void parseProgress(Options& o, std::string_view value, const std::string& name) {
    o.progress = parseProgressPeriod(value, name);
}

bool progressVariableApplies(const Options& o) {
    return (o.headless || o.benchmark) && !o.exportAssets && !o.listGpus && !o.help && !o.version &&
           !o.progress;
}

void applyProgressVariable(Options& o, const char* value) {
    if (!progressVariableApplies(o) || value == nullptr || *value == '\0') return;
    o.progress = parseProgressPeriod(value, kProgressVariable);
}

}  // namespace crystals
