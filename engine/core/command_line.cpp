#include "core/command_line.hpp"

#include <algorithm>
#include <optional>
#include <utility>

namespace crystals {
namespace {

std::optional<std::size_t> findLong(std::span<const OptionName> table, std::string_view name) {
    for (std::size_t row = 0; row < table.size(); ++row)
        if (table[row].longName != nullptr && name == table[row].longName) return row;
    return std::nullopt;
}

std::optional<std::size_t> findShort(std::span<const OptionName> table, char name) {
    for (std::size_t row = 0; row < table.size(); ++row)
        if (table[row].shortName != 0 && table[row].shortName == name) return row;
    return std::nullopt;
}

// "-a, --msaa N" or "    --out PATH": the left column of a help line.
std::string synopsis(const OptionName& spec) {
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
std::size_t valueCount(const OptionName& spec) {
    const std::string_view names = spec.valueName;
    return std::size_t(std::count(names.begin(), names.end(), ' ')) + 1;
}

std::vector<std::string_view> words(std::string_view text) {
    std::vector<std::string_view> out;
    for (std::size_t start = 0; start <= text.size();) {
        const std::size_t space = std::min(text.find(' ', start), text.size());
        out.push_back(text.substr(start, space - start));
        start = space + 1;
    }
    return out;
}

std::string expand(std::string help, std::span<const HelpPlaceholder> placeholders) {
    for (const HelpPlaceholder& p : placeholders)
        for (std::size_t at = help.find(p.name); at != std::string::npos;
             at = help.find(p.name, at + p.value.size()))
            help.replace(at, p.name.size(), p.value);
    return help;
}

}  // namespace

namespace detail {

void parseArguments(std::span<const OptionName> table, std::span<const std::string_view> args,
                    bool takesPositional, ParsedArguments& found) {
    bool optionsDone = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view arg = args[i];
        if (takesPositional && (optionsDone || arg == "--")) {
            if (optionsDone) found.positional(arg);
            optionsDone = true;
            continue;
        }
        std::optional<std::size_t> row;
        std::string name;  // as spelled, without any "=value"
        std::optional<std::string_view> inlineValue;
        if (arg.size() > 2 && arg.substr(0, 2) == "--") {
            const std::size_t eq = arg.find('=');
            name = std::string(arg.substr(0, eq));
            if (eq != std::string_view::npos) inlineValue = arg.substr(eq + 1);
            row = findLong(table, std::string_view(name).substr(2));
        } else if (arg.size() >= 2 && arg[0] == '-' && arg[1] != '-') {
            name = std::string(arg.substr(0, 2));
            row = findShort(table, arg[1]);
            // "-a4" and "-a=4" for options with a value; a flag takes nothing after its letter.
            if (arg.size() > 2) {
                if (row && table[*row].valueName == nullptr) row.reset();
                inlineValue = arg.substr(arg[2] == '=' ? 3 : 2);
            }
            if (!row) name = std::string(arg);
        } else if (takesPositional) {
            found.positional(arg);
            continue;
        } else {
            throw UsageError("unexpected argument \"" + std::string(arg) +
                             "\" (options start with - or --; see --help)");
        }
        if (!row) throw UsageError("unknown option \"" + name + "\" (see --help)");
        const OptionName& spec = table[*row];

        if (spec.valueName == nullptr) {
            if (inlineValue)
                throw UsageError(name + ": takes no value, got \"" + std::string(*inlineValue) +
                                 '"');
            found.option(*row, {}, name);
            continue;
        }
        const std::size_t count = valueCount(spec);
        if (inlineValue && count > 1)
            throw UsageError(name + ": takes " + spec.valueName + " as separate arguments");
        if (inlineValue) {
            found.option(*row, *inlineValue, name);
            continue;
        }
        for (std::size_t v = 0; v < count; ++v) {
            // A following "--option" means the value was forgotten; "-1,2,3:..." is a value.
            const bool missing = i + 1 >= args.size() || args[i + 1].substr(0, 2) == "--";
            if (missing)
                throw UsageError(name + ": missing value (expected " + spec.valueName + ")");
            found.option(*row, args[++i], name);
        }
    }
}

}  // namespace detail

bool helpAsked(std::span<const std::string_view> args) {
    for (std::string_view a : args) {
        if (a == "--") return false;
        if (a == "--help" || a == "-h") return true;
    }
    return false;
}

std::string optionHelp(std::span<const OptionName> table,
                       std::span<const HelpPlaceholder> placeholders) {
    std::vector<std::pair<std::string, std::string>> rows;
    std::size_t column = 0;
    for (const OptionName& spec : table) {
        std::string left = synopsis(spec);
        column = std::max(column, left.size());
        rows.emplace_back(std::move(left), expand(spec.help, placeholders));
    }
    constexpr std::size_t kWidth = 100;
    const std::size_t indent = column + 4;
    std::string text;
    for (const auto& [left, help] : rows) {
        std::string line = "  " + left;
        line.append(indent - line.size(), ' ');
        std::size_t lineStart = 0;
        for (const std::string_view word : words(help)) {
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
