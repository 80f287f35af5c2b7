#include "cli/option_parser.hpp"

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "cli/text_values.hpp"
#include "cli/usage_error.hpp"

namespace crystals {
namespace {

const OptionSpec* findLong(std::span<const OptionSpec> table, std::string_view name) {
    for (const OptionSpec& spec : table)
        if (spec.longName != nullptr && name == spec.longName) return &spec;
    return nullptr;
}

const OptionSpec* findShort(std::span<const OptionSpec> table, char name) {
    for (const OptionSpec& spec : table)
        if (spec.shortName != 0 && spec.shortName == name) return &spec;
    return nullptr;
}

// "-a, --msaa N" or "    --out PATH": the left column of a help line.
std::string synopsis(const OptionSpec& spec) {
    std::string left = spec.shortName != 0 ? std::string("-") + spec.shortName : "  ";
    if (spec.longName != nullptr) {
        left += spec.shortName != 0 ? ", --" : "  --";
        left += spec.longName;
    }
    if (spec.valueName != nullptr) {
        left += ' ';
        left += spec.valueName;
    }
    return left;
}

// "EXPECTED ACTUAL" takes two values.
size_t valueCount(const OptionSpec& spec) {
    return split(spec.valueName, ' ').size();
}

std::string expand(std::string help, std::span<const HelpPlaceholder> placeholders) {
    for (const HelpPlaceholder& p : placeholders)
        for (size_t at = help.find(p.name); at != std::string::npos;
             at = help.find(p.name, at + p.value.size()))
            help.replace(at, p.name.size(), p.value);
    return help;
}

}  // namespace

void parseWithTable(std::span<const OptionSpec> table, std::span<const char* const> args,
                    Options& options) {
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string_view arg = args[i] != nullptr ? args[i] : "";
        const OptionSpec* spec = nullptr;
        std::string name;  // as spelled, without any "=value"
        std::optional<std::string_view> inlineValue;
        if (arg.size() > 2 && arg.substr(0, 2) == "--") {
            const size_t eq = arg.find('=');
            name = std::string(arg.substr(0, eq));
            if (eq != std::string_view::npos) inlineValue = arg.substr(eq + 1);
            spec = findLong(table, std::string_view(name).substr(2));
        } else if (arg.size() >= 2 && arg[0] == '-' && arg[1] != '-') {
            name = std::string(arg.substr(0, 2));
            spec = findShort(table, arg[1]);
            // "-a4" and "-a=4" for options with a value; a flag takes nothing after its letter.
            if (arg.size() > 2) {
                if (spec != nullptr && spec->valueName == nullptr) spec = nullptr;
                inlineValue = arg.substr(arg[2] == '=' ? 3 : 2);
            }
            if (spec == nullptr) name = std::string(arg);
        } else {
            throw UsageError("unexpected argument \"" + std::string(arg) +
                             "\" (options start with - or --; see --help)");
        }
        if (spec == nullptr) throw UsageError("unknown option \"" + name + "\" (see --help)");

        if (spec->valueName == nullptr) {
            if (inlineValue)
                throw UsageError(name + ": takes no value, got \"" + std::string(*inlineValue) +
                                 '"');
            spec->parse(options, {}, name);
            continue;
        }
        const size_t count = valueCount(*spec);
        if (inlineValue && count > 1)
            throw UsageError(name + ": takes " + spec->valueName + " as separate arguments");
        if (inlineValue) {
            spec->parse(options, *inlineValue, name);
            continue;
        }
        for (size_t v = 0; v < count; ++v) {
            // A following "--option" means the value was forgotten; "-1,2,3:..." is a value.
            const bool missing = i + 1 >= args.size() || args[i + 1] == nullptr ||
                                 std::string_view(args[i + 1]).substr(0, 2) == "--";
            if (missing)
                throw UsageError(name + ": missing value (expected " + spec->valueName + ")");
            spec->parse(options, args[++i], name);
        }
    }
}

std::string optionHelp(std::span<const OptionSpec> table,
                       std::span<const HelpPlaceholder> placeholders) {
    std::vector<std::pair<std::string, std::string>> rows;
    size_t column = 0;
    for (const OptionSpec& spec : table) {
        std::string left = synopsis(spec);
        column = std::max(column, left.size());
        rows.emplace_back(std::move(left), expand(spec.help, placeholders));
    }
    constexpr size_t kWidth = 100;
    const size_t indent = column + 4;
    std::string text;
    for (const auto& [left, help] : rows) {
        std::string line = "  " + left;
        line.append(indent - line.size(), ' ');
        size_t lineStart = 0;
        for (const std::string_view word : split(help, ' ')) {
            if (line.size() - lineStart > indent &&
                line.size() - lineStart + 1 + word.size() > kWidth) {
                line += '\n';
                lineStart = line.size();
                line.append(indent, ' ');
            } else if (line.size() - lineStart > indent) {
                line += ' ';
            }
            line += word;
        }
        text += line;
        text += '\n';
    }
    return text;
}

}  // namespace crystals
