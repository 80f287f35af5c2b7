// The resgen command line: one table of commands, each with its synopsis, help text and option
// table (core/command_line.hpp, as crystals' and glslbake's), and the conventions they share (exit
// 1 for data errors, 2 for usage errors).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include "core/command_line.hpp"

namespace resgen {

inline constexpr int exitData = 1;
inline constexpr int exitUsage = 2;

// Thrown for a bad command line (by each command's option table too, core/command_line.hpp):
// main prints it with the command's synopsis, exits 2.
using crystals::UsageError;

using Args = std::span<const std::string_view>;

// A command's arguments: its option table applied to `args`; `positional` takes, in order
// among the options, the arguments that are none (without it, each is a usage error).
template <class Arguments, std::size_t N>
Arguments parseArguments(
    const crystals::OptionRow<Arguments> (&table)[N], Args args,
    std::type_identity_t<crystals::PositionalFn<Arguments>> positional = nullptr) {
    Arguments parsed;
    crystals::parseOptions(table, args, parsed, positional);
    return parsed;
}

struct Command {
    std::string_view name;      // first argument selecting it; empty for packing
    std::string_view synopsis;  // "resgen list ARCHIVE"
    std::string_view summary;   // a line for the command list of resgen --help ("lists ...")
    std::string_view help;      // what it does
    std::string (*options)();   // its option table's help lines; nullptr: it takes none
    int (*run)(Args args);      // args after the command name
};

std::span<const Command> commands();
void printHelp(const Command& c);

int runPack(Args args);
int runList(Args args);
int runExtract(Args args);
int runResread(Args args);
int runUnpack(Args args);
int runVerify(Args args);
int runBake(Args args);

// The help lines of each command's option table (in the command's own file).
std::string packOptionHelp();
std::string extractOptionHelp();
std::string unpackOptionHelp();
std::string bakeOptionHelp();

// Writes through `write(fd, label)` to OUT: atomically when OUT is new or a regular file (a
// symbolic link's target is replaced), in place when it is anything else (a device, a FIFO),
// to standard output when OUT is absent or "-". Refused on a terminal.
void writeOutput(const std::optional<std::filesystem::path>& out,
                 const std::function<void(int fd, const std::string& label)>& write);

}  // namespace resgen
