// Commands reading an archive: list, extract (and resread), verify.
#include <cinttypes>
#include <cstdio>
#include <string>

#include "cli.hpp"
#include "entry_copy.hpp"
#include "res/archive.hpp"

namespace resgen {
namespace {

struct ReadArguments {
    std::vector<std::string_view> positional;
    std::optional<std::filesystem::path> out;
};

void addPositional(ReadArguments& r, std::string_view a) {
    r.positional.push_back(a);
}

const crystals::OptionRow<ReadArguments> kExtractOptions[] = {
    {nullptr, 'o', "FILE", "Write to FILE (- is standard output) instead of standard output.",
     [](ReadArguments& r, std::string_view v, const std::string&) { r.out = v; }},
};

// list, verify and resread take no option.
std::vector<std::string_view> positional(Args args) {
    ReadArguments r;
    crystals::parseOptions(std::span<const crystals::OptionRow<ReadArguments>>(), args, r,
                           addPositional);
    return r.positional;
}

int extract(Args args, bool allowOutput) {
    ReadArguments r;
    if (allowOutput)
        crystals::parseOptions(kExtractOptions, args, r, addPositional);
    else
        r.positional = positional(args);
    const auto& pos = r.positional;
    if (pos.size() != 2) throw UsageError("expected ARCHIVE NAME");
    const res::Archive a = openArchive(pos[0]);
    const res::EntryView* e = a.find(pos[1]);
    if (!e) throw res::Error(a.label() + ": no entry named \"" + std::string(pos[1]) + "\"");
    const auto index = static_cast<std::size_t>(e - a.entries().data());
    writeOutput(r.out, [&](int fd, const std::string& label) { copyEntry(a, index, fd, label); });
    return 0;
}

}  // namespace

std::string extractOptionHelp() {
    return crystals::optionHelp(kExtractOptions);
}

int runList(Args args) {
    const auto pos = positional(args);
    if (pos.size() != 1) throw UsageError("expected one ARCHIVE");
    const res::Archive a = openArchive(pos[0]);
    for (std::size_t i = 0; i < a.entries().size(); ++i) {
        const res::EntryView& e = a.entries()[i];
        std::fwrite(e.name.data(), 1, e.name.size(), stdout);
        std::printf("\t%" PRIu32 "\t%" PRIu32 "\n", a.dataSize(i), a.byteOffset(i));
    }
    if (std::fflush(stdout) != 0) throw res::Error("standard output: write failed");
    return 0;
}

int runExtract(Args args) {
    return extract(args, true);
}
int runResread(Args args) {
    return extract(args, false);
}

int runVerify(Args args) {
    const auto pos = positional(args);
    if (pos.size() != 1) throw UsageError("expected one ARCHIVE");
    const res::Archive a = openArchive(pos[0]);
    a.verify();
    std::printf("%s: %zu entries, %s\n", a.label().c_str(), a.entries().size(),
                a.hasChecksums() ? "structure and CRC-32C checksums OK"
                                 : "structure OK (no checksums: a 2014-style archive)");
    return 0;
}

}  // namespace resgen
