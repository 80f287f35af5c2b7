// resgen: packs files into a RES archive, or lists, extracts, unpacks and verifies one.
// Invoked as `resread`, it is the 2014 tool's extract mode: resread ARCHIVE NAME.
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "cli.hpp"
#include "res/archive.hpp"

#ifndef CRYSTALS_VERSION
#define CRYSTALS_VERSION "unknown"
#endif

namespace resgen {
namespace {

constexpr Command packCommand{
    "",
    "resgen [--replace] [--no-checksums] [--allow-empty] [-o OUT] [-C DIR] FILE...",
    "packs FILEs into an archive",
    "Packs the FILEs into a RES v1 archive, written to standard output or, with -o, to OUT\n"
    "(atomically: a temporary file in OUT's folder, renamed over OUT when complete).\n"
    "-o - is standard output; an OUT that exists and is not a regular file (a device, a\n"
    "FIFO, /dev/stdout) is written in place; a symbolic link OUT is kept and its target\n"
    "replaced (one to a missing file is refused).\n"
    "An entry is named by its FILE argument; after -C DIR, FILEs are read relative to DIR\n"
    "and named relative to it, as tar does. FILEs that are RES archives are merged: their\n"
    "entries are added under their own names. A name given twice is an error unless\n"
    "--replace keeps the last. Entries are sorted by name; each one's data starts on a\n"
    "16-byte boundary; a reserved .res-checksums entry holds CRC-32C checksums unless\n"
    "--no-checksums. The same inputs always give the same bytes. Without any FILE nothing\n"
    "is written (exit status 2) unless --allow-empty asks for an empty archive. A leading\n"
    "./ of a FILE is not part of its name (what $(find . -type f) gives packs as named).\n"
    "Names follow the one rule resgen unpack writes by: relative, without a \"..\"\n"
    "component, not ending in '/'. A FILE that would name an entry otherwise (../a.txt,\n"
    "/tmp/a.txt) is a usage error, nothing written: name it relative to a folder with -C\n"
    "(resgen -C /tmp a.txt); such a name in an archive merged is an error (exit status 1).",
    packOptionHelp,
    runPack};

constexpr Command table[] = {
    {"list", "resgen list ARCHIVE", "lists the entries",
     "Prints one line per entry: name, size and data offset, separated by tabs.\n"
     "The reserved .res-checksums entry is not listed.",
     nullptr, runList},
    {"extract", "resgen extract ARCHIVE NAME [-o FILE]", "writes one entry's bytes",
     "Writes the entry NAME's bytes to standard output, or to FILE as packing's -o does\n"
     "(atomically; devices and FIFOs in place; - is standard output).\n"
     "Its checksum is checked when the archive has one.",
     extractOptionHelp, runExtract},
    {"unpack", "resgen unpack ARCHIVE [-C DIR]", "writes every entry as a file",
     "Writes every entry as a file under DIR (default: the current folder), creating\n"
     "folders. Absolute names and names with \"..\" components are refused before anything\n"
     "is written, and so is a name whose folder in DIR is a symbolic link (no link below\n"
     "DIR is followed) or not a folder. Each file is written under a temporary name and\n"
     "renamed over any old one: a link there is replaced, never written through, and an\n"
     "entry that fails (a checksum mismatch) leaves the old file untouched. On failure the\n"
     "message says which entries were already unpacked.",
     unpackOptionHelp, runUnpack},
    {"verify", "resgen verify ARCHIVE", "checks the structure and the checksums",
     "Checks the archive's structure and, when it has them, every checksum.\n"
     "Exit status 0 when valid, 1 otherwise.",
     nullptr, runVerify},
    {"bake", "resgen bake --name NAME --frag FILE [--vert FILE] [-o OUT]",
     "compiles a GL program into an archive",
     "Compiles a GL 3.3 program (the vertex stage defaults to the engine's full-screen\n"
     "post/fullscreen.vert, embedded in resgen) to Vulkan SPIR-V and packs it as the engine's\n"
     "programs are: programs/NAME.vert.spv, programs/NAME.frag.spv, programs/NAME.reflect.\n"
     "crystals --assets OUT --effects NAME then runs it without compiling. Compile errors\n"
     "print as FILE:LINE: message; exit status 1.",
     bakeOptionHelp, runBake},
};

constexpr Command resreadCommand{"resread",
                                 "resread ARCHIVE NAME",
                                 "writes one entry's bytes",
                                 "Writes the entry NAME's bytes to standard output (the 2014 "
                                 "tool's extract mode).",
                                 nullptr,
                                 runResread};

// "list, extract, unpack, verify, bake": the commands, for messages.
std::string commandNames() {
    std::string names;
    for (const Command& c : commands()) names += (names.empty() ? "" : ", ") + std::string(c.name);
    return names;
}

// A first argument that reads as a mistyped command (`resgen lst x.res`): a plain word, no
// file of that name. Anything with a '/' or a '.' is a FILE, and packing names it if missing.
bool looksLikeACommand(std::string_view first) {
    if (first.empty() || first[0] == '-') return false;
    if (first.find_first_of("/.") != std::string_view::npos) return false;
    std::error_code error;
    return !std::filesystem::exists(std::filesystem::path(first), error);
}

int dispatch(const Command& c, Args args) {
    if (crystals::helpAsked(args)) {
        printHelp(c);
        return 0;
    }
    try {
        return c.run(args);
    } catch (const UsageError& e) {
        std::fprintf(stderr, "resgen: %s\nusage: %s\n", e.what(), std::string(c.synopsis).c_str());
        return exitUsage;
    }
}

}  // namespace

std::span<const Command> commands() {
    return table;
}

void printHelp(const Command& c) {
    std::printf("usage: %s\n\n%s\n", std::string(c.synopsis).c_str(), std::string(c.help).c_str());
    if (c.options) std::printf("\nOptions:\n%s", c.options().c_str());
    if (!c.name.empty()) return;
    // One line each, the synopsis and its summary two spaces apart at least: help2man makes
    // each such line an entry of its own in the man page.
    std::printf("\nCommands (resgen COMMAND --help explains one):\n");
    for (const Command& other : commands())
        std::printf("  %-38s  %s\n", std::string(other.synopsis).c_str(),
                    std::string(other.summary).c_str());
    std::printf("  %-38s  %s\n", "resgen --version", "prints the version");
}

}  // namespace resgen

int main(int argc, char** argv) {
    using namespace resgen;
    std::signal(SIGXFSZ, SIG_IGN);  // a file size limit makes write() fail instead of killing us
    std::signal(SIGPIPE, SIG_IGN);  // a closed pipe makes write() fail with EPIPE
    const std::vector<std::string_view> all(argv + (argc > 0 ? 1 : 0), argv + argc);
    const Args args(all);
    const std::string self = argc > 0 ? std::filesystem::path(argv[0]).filename().string() : "";
    try {
        if (self == "resread") return dispatch(resreadCommand, args);
        if (!args.empty()) {
            for (const Command& c : commands())
                if (args[0] == c.name) return dispatch(c, args.subspan(1));
            if (args[0] == "--version") {
                std::printf("resgen " CRYSTALS_VERSION "\n");
                return 0;
            }
            if (looksLikeACommand(args[0]) && !crystals::helpAsked(args)) {
                std::fprintf(stderr,
                             "resgen: unknown command '%s' (commands: %s; or files to pack)\n"
                             "Try 'resgen --help'.\n",
                             std::string(args[0]).c_str(), commandNames().c_str());
                return exitUsage;
            }
        }
        return dispatch(packCommand, args);
    } catch (const std::exception& e) {  // res::Error, filesystem errors: data errors
        std::fprintf(stderr, "resgen: %s\n", e.what());
        return exitData;
    }
}
