// resgen [options] FILE...: packs files (merging RES inputs) into one archive.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"
#include "res/entry_name.hpp"
#include "res/writer.hpp"

namespace resgen {
namespace {

// The entry a FILE argument names: without leading "./" (what `find .` prints), so that
// `resgen -C DIR $(cd DIR && find . -type f)` names the entries as the engine looks them up.
std::string entryName(std::string_view file) {
    while (file.starts_with("./")) {
        file.remove_prefix(2);
        while (file.starts_with('/')) file.remove_prefix(1);
    }
    return std::string(file);
}

// A FILE whose entry name breaks the archives' one rule (res/entry_name.hpp): refused as a
// usage error before anything is read, with the -C form that names it well.
void checkEntryName(const std::string& name, std::string_view file) {
    const std::string problem = res::entryNameProblem(name);
    if (problem.empty()) return;
    const std::filesystem::path path(file);
    const std::string hint =
        path.is_absolute() && path.has_filename()
            ? "resgen -C " + path.parent_path().string() + " " + path.filename().string()
            : "resgen -C DIR FILE...";
    throw UsageError(std::string(file) + ": it would be the entry \"" + name + "\", " + problem +
                     ", which resgen unpack refuses: name FILEs relative to a folder with -C (" +
                     hint + ")");
}

struct Input {
    std::string name;
    std::filesystem::path path;
    std::string origin;
};

struct PackArguments {
    res::WriteOptions options;
    bool allowEmpty = false;
    std::optional<std::filesystem::path> out;
    std::optional<std::filesystem::path> dir;  // the last -C: the FILEs after it are in it
    std::vector<Input> inputs;
};

void addFile(PackArguments& p, std::string_view a) {
    Input in{entryName(a), std::filesystem::path(a), std::string(a)};
    if (in.name.empty())
        throw UsageError(a.empty() ? std::string("empty FILE argument")
                                   : std::string(a) + ": a FILE names no entry");
    checkEntryName(in.name, a);
    if (p.dir) {
        if (in.path.is_absolute())
            throw UsageError(in.name + ": an absolute FILE after -C " + p.dir->string() +
                             ": name it relative to that folder");
        in.path = *p.dir / in.path;
        in.origin = in.path.string();
    }
    p.inputs.push_back(std::move(in));
}

const crystals::OptionRow<PackArguments> kPackOptions[] = {
    {"replace", 0, nullptr, "A name given twice keeps its last FILE (else an error).",
     [](PackArguments& p, std::string_view, const std::string&) { p.options.replace = true; }},
    {"no-checksums", 0, nullptr, "No .res-checksums entry (a 2014-style archive).",
     [](PackArguments& p, std::string_view, const std::string&) { p.options.checksums = false; }},
    {"allow-empty", 0, nullptr, "Without any FILE, write an empty archive (else exit status 2).",
     [](PackArguments& p, std::string_view, const std::string&) { p.allowEmpty = true; }},
    {nullptr, 'o', "OUT", "Write to OUT (- is standard output) instead of standard output.",
     [](PackArguments& p, std::string_view v, const std::string&) { p.out = v; }},
    {nullptr, 'C', "DIR", "Read the FILEs after it relative to DIR, and name them so.",
     [](PackArguments& p, std::string_view v, const std::string&) { p.dir = v; }},
};

}  // namespace

std::string packOptionHelp() {
    return crystals::optionHelp(kPackOptions);
}

int runPack(Args args) {
    PackArguments p = parseArguments(kPackOptions, args, addFile);
    // An empty list is most often an empty $(find ...): writing an empty archive would destroy
    // the old one.
    if (p.inputs.empty() && !p.allowEmpty)
        throw UsageError(
            "no input FILEs given: refusing to write an empty archive (pass --allow-empty "
            "to write one)");
    // Plan first (stat the files, read RES inputs' tables), then stream.
    res::Writer writer(p.options);
    for (Input& in : p.inputs) writer.addInput(std::move(in.name), in.path, in.origin);
    writer.archiveSize();
    writeOutput(p.out, [&](int fd, const std::string& label) { writer.write(fd, label); });
    return 0;
}

}  // namespace resgen
