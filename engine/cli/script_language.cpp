#include "cli/script_language.hpp"

#include <algorithm>
#include <limits>
#include <optional>

#include "cli/options.hpp"
#include "cli/script_keys.hpp"
#include "cli/text_values.hpp"
#include "cli/usage_error.hpp"

namespace crystals {
namespace {

// `action` of an item: false when it is none of the language's actions.
bool parseAction(std::string_view action, ScriptStep& step) {
    using Kind = ScriptStep::Kind;
    if (action.substr(0, 5) == "size=") {
        step.kind = Kind::Size;
        return toPair(action.substr(5), 'x', 1, static_cast<int>(kMaxImageSide), step.x, step.y);
    }
    if (action.substr(0, 5) == "drag=") {
        step.kind = Kind::Drag;
        return toPair(action.substr(5), ':', -65536, 65536, step.x, step.y);
    }
    if (action == "iconify" || action == "restore" || action == "close") {
        step.kind = action == "iconify"   ? Kind::Iconify
                    : action == "restore" ? Kind::Restore
                                          : Kind::Close;
        return true;
    }
    std::string_view key = action;
    if (key.front() == '+' || key.front() == '-') {
        step.kind = key.front() == '+' ? Kind::Press : Kind::Release;
        key.remove_prefix(1);
    }
    step.key = std::string(key);
    const auto names = scriptKeyNames();
    return std::find(names.begin(), names.end(), key) != names.end();
}

}  // namespace

std::vector<ScriptStep> parseScript(std::string_view value, const std::string& option) {
    std::vector<ScriptStep> steps;
    for (const std::string_view rawItem : split(value, ',')) {
        const std::string_view item = trim(rawItem);
        const size_t at = item.rfind('@');
        const auto frame =
            at == std::string_view::npos
                ? std::nullopt
                : toUnsigned(item.substr(at + 1), 0, std::numeric_limits<uint32_t>::max());
        const std::string_view action = item.substr(0, at);
        ScriptStep step{ScriptStep::Kind::Tap, {}, 0, 0, static_cast<uint32_t>(frame.value_or(0))};
        if (!frame || action.empty() || !parseAction(action, step))
            throw UsageError(option + ": bad item \"" + std::string(item) +
                             "\": expected ACTION@FRAME, ACTION a key (A..Z, 0..9, Escape, F11, "
                             "F12, Up, Down, Left, Right, Space, Enter, Tab; +KEY holds it, -KEY "
                             "releases it), size=WxH, drag=DX:DY, iconify, restore or close");
        steps.push_back(step);
    }
    std::stable_sort(steps.begin(), steps.end(),
                     [](const ScriptStep& a, const ScriptStep& b) { return a.frame < b.frame; });
    return steps;
}

}  // namespace crystals
