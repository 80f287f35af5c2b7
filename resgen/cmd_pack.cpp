// resgen [options] FILE...: packs files (merging RES inputs) into one archive.
#include <optional>
#include <string>
#include <string_view>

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

}  // namespace

int runPack(Args args) {
    res::WriteOptions options;
    bool allowEmpty = false;
    std::optional<std::filesystem::path> out;
    std::optional<std::filesystem::path> dir;
    struct Input {
        std::string name;
        std::filesystem::path path;
        std::string origin;
    };
    std::vector<Input> inputs;
    bool optionsDone = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        auto value = [&](std::string_view option) {
            if (i + 1 >= args.size()) throw UsageError(std::string(option) + " needs a value");
            return std::filesystem::path(args[++i]);
        };
        if (!optionsDone && a == "--") {
            optionsDone = true;
        } else if (!optionsDone && a == "--replace") {
            options.replace = true;
        } else if (!optionsDone && a == "--allow-empty") {
            allowEmpty = true;
        } else if (!optionsDone && a == "--no-checksums") {
            options.checksums = false;
        } else if (!optionsDone && a == "-o") {
            out = value(a);
        } else if (!optionsDone && a == "-C") {
            dir = value(a);
        } else if (!optionsDone && a.size() > 1 && a[0] == '-') {
            throw UsageError("unknown option " + std::string(a));
        } else {
            Input in{entryName(a), std::filesystem::path(a), std::string(a)};
            if (in.name.empty())
                throw UsageError(a.empty() ? std::string("empty FILE argument")
                                           : std::string(a) + ": a FILE names no entry");
            checkEntryName(in.name, a);
            if (dir) {
                if (in.path.is_absolute())
                    throw UsageError(in.name + ": an absolute FILE after -C " + dir->string() +
                                     ": name it relative to that folder");
                in.path = *dir / in.path;
                in.origin = in.path.string();
            }
            inputs.push_back(std::move(in));
        }
    }
    // An empty list is most often an empty $(find ...): writing an empty archive would destroy
    // the old one.
    if (inputs.empty() && !allowEmpty)
        throw UsageError(
            "no input FILEs given: refusing to write an empty archive (pass --allow-empty "
            "to write one)");
    // Plan first (stat the files, read RES inputs' tables), then stream.
    res::Writer writer(options);
    for (Input& in : inputs) writer.addInput(std::move(in.name), in.path, in.origin);
    writer.archiveSize();
    writeOutput(out, [&](int fd, const std::string& label) { writer.write(fd, label); });
    return 0;
}

}  // namespace resgen
