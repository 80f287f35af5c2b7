// The resgen command line: one table of commands, each with its synopsis and help text, and
// the conventions they share (exit 1 for data errors, 2 for usage errors).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace resgen {

inline constexpr int exitData = 1;
inline constexpr int exitUsage = 2;

// Thrown for a bad command line: main prints it with the command's synopsis, exits 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

using Args = std::span<const std::string_view>;

struct Command {
    std::string_view name;      // first argument selecting it; empty for packing
    std::string_view synopsis;  // "resgen list ARCHIVE"
    std::string_view summary;   // a line for the command list of resgen --help ("lists ...")
    std::string_view help;      // what it does, its options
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

bool wantsHelp(Args args);  // --help or -h anywhere before "--"

// Writes through `write(fd, label)` to OUT: atomically when OUT is new or a regular file (a
// symbolic link's target is replaced), in place when it is anything else (a device, a FIFO),
// to standard output when OUT is absent or "-". Refused on a terminal.
void writeOutput(const std::optional<std::filesystem::path>& out,
                 const std::function<void(int fd, const std::string& label)>& write);

}  // namespace resgen
