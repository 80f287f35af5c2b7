// The command line of every program (crystals, resgen, glslbake): a table of options that a
// program declares for the state it fills, each row with its names, value syntax, help line
// and what a value does to that state. The parser and the help lines are made from it, so
// that the three programs take options, and refuse them, alike.
#pragma once

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace crystals {

// A bad command line: exit status 2, a message that names the option as the user spelled it
// and what it expected.
class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// One row, whatever its program: how it is spelled and helped.
struct OptionName {
    const char* longName;  // without "--", or nullptr
    char shortName;        // without "-", or 0
    // nullptr for a flag; "EXPECTED ACTUAL": two values, each handed to the parse in turn
    const char* valueName;
    const char* help;  // may hold {placeholders}, see optionHelp
};

// One row of a program whose options fill a `State`: `parse` stores `value` (empty for a
// flag), or throws UsageError; `name` is the option as the user spelled it ("--msaa", "-a").
template <class State>
struct OptionRow {
    const char* longName;
    char shortName;
    const char* valueName;
    const char* help;
    void (*parse)(State& state, std::string_view value, const std::string& name);
};

// An argument that is no option, handed on in order among the options (resgen's -C DIR applies
// to the FILEs after it). A table without one refuses every such argument.
template <class State>
using PositionalFn = void (*)(State& state, std::string_view argument);

// --name VALUE, --name=VALUE, -n VALUE, -nVALUE, -n=VALUE and flags; with positional
// arguments taken, "--" ends the options. Throws UsageError: `unknown option "--x" (see
// --help)`, `--x: missing value (expected N)`, `--x: takes no value, got "v"`, `unexpected
// argument "x" (options start with - or --; see --help)`.
template <class State>
void parseOptions(std::span<const OptionRow<State>> table, std::span<const std::string_view> args,
                  State& state, std::type_identity_t<PositionalFn<State>> positional = nullptr);

// Whether --help or -h comes before any "--": a program that answers it whatever else is on
// the line (resgen, glslbake).
bool helpAsked(std::span<const std::string_view> args);

// A text that help lines name as {name}.
struct HelpPlaceholder {
    std::string_view name;  // with the braces
    std::string value;
};

// One entry per row, in table order, wrapped at 100 columns under the help column.
std::string optionHelp(std::span<const OptionName> table,
                       std::span<const HelpPlaceholder> placeholders = {});
template <class State>
std::string optionHelp(std::span<const OptionRow<State>> table,
                       std::span<const HelpPlaceholder> placeholders = {});

namespace detail {

// What the parser found, in order: option `row` with `value` spelled `name`, or an argument.
class ParsedArguments {
  public:
    virtual void option(std::size_t row, std::string_view value, const std::string& name) = 0;
    virtual void positional(std::string_view argument) = 0;

  protected:
    ~ParsedArguments() = default;
};

void parseArguments(std::span<const OptionName> table, std::span<const std::string_view> args,
                    bool takesPositional, ParsedArguments& found);

template <class State>
std::vector<OptionName> namesOf(std::span<const OptionRow<State>> table) {
    std::vector<OptionName> names;
    for (const OptionRow<State>& row : table)
        names.push_back({row.longName, row.shortName, row.valueName, row.help});
    return names;
}

}  // namespace detail

template <class State, std::size_t N>
void parseOptions(const OptionRow<State> (&table)[N], std::span<const std::string_view> args,
                  State& state, std::type_identity_t<PositionalFn<State>> positional = nullptr) {
    parseOptions(std::span<const OptionRow<State>>(table), args, state, positional);
}

template <class State, std::size_t N>
std::string optionHelp(const OptionRow<State> (&table)[N],
                       std::span<const HelpPlaceholder> placeholders = {}) {
    return optionHelp(std::span<const OptionRow<State>>(table), placeholders);
}

template <class State>
void parseOptions(std::span<const OptionRow<State>> table, std::span<const std::string_view> args,
                  State& state, std::type_identity_t<PositionalFn<State>> positional) {
    struct Found final : detail::ParsedArguments {
        std::span<const OptionRow<State>> table;
        State& state;
        PositionalFn<State> take;
        Found(std::span<const OptionRow<State>> t, State& s, PositionalFn<State> p)
            : table(t), state(s), take(p) {}
        void option(std::size_t row, std::string_view value, const std::string& name) override {
            table[row].parse(state, value, name);
        }
        void positional(std::string_view argument) override { take(state, argument); }
    } found(table, state, positional);
    detail::parseArguments(detail::namesOf(table), args, positional != nullptr, found);
}

template <class State>
std::string optionHelp(std::span<const OptionRow<State>> table,
                       std::span<const HelpPlaceholder> placeholders) {
    return optionHelp(std::span<const OptionName>(detail::namesOf(table)), placeholders);
}

}  // namespace crystals
