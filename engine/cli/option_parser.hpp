// The generic side of the command line: a table of options, each row with its names, value
// syntax, help line and parse function, from which the parser and the help lines are made.
// The rows of `crystals` are in options.cpp; adding an option is adding one row.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace crystals {

struct Options;

// Stores `value` in `options`, or throws UsageError; `name` is the option as the user spelled
// it ("--msaa", "-a"), which error messages start with.
using ParseFn = void (*)(Options& options, std::string_view value, const std::string& name);

struct OptionSpec {
    const char* longName;  // without "--", or nullptr
    char shortName;        // without "-", or 0
    // nullptr for a flag; "EXPECTED ACTUAL": two values, each handed to `parse` in turn
    const char* valueName;
    const char* help;  // may hold {placeholders}, see optionHelp
    ParseFn parse;
};

// Parses `args` (argv without argv[0]) into `options`: --name VALUE, --name=VALUE, -n VALUE,
// -nVALUE, -n=VALUE and flags. Throws UsageError.
void parseWithTable(std::span<const OptionSpec> table, std::span<const char* const> args,
                    Options& options);

// A text that help lines name as {name}.
struct HelpPlaceholder {
    std::string_view name;  // with the braces
    std::string value;
};

// One entry per row, in table order, wrapped at 100 columns under the help column.
std::string optionHelp(std::span<const OptionSpec> table,
                       std::span<const HelpPlaceholder> placeholders);

}  // namespace crystals
