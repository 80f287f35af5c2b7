// resgen unpack ARCHIVE [-C DIR]: every entry as a file under DIR. All names, and the folders
// already there, are checked before the first file is written; see unpack_tree.hpp for how
// files are written.
#include <cstdio>

#include "cli.hpp"
#include "entry_copy.hpp"
#include "res/archive.hpp"
#include "res/entry_name.hpp"
#include "unpack_tree.hpp"

namespace resgen {
namespace {

std::string quoted(std::string_view name) {
    return "\"" + std::string(name) + "\"";
}

// What a failed unpack leaves: the first `done` entries, in table order.
std::string progress(const res::Archive& a, std::size_t done, const std::filesystem::path& dir) {
    std::string s = "unpacked " + std::to_string(done) + " of " +
                    std::to_string(a.entries().size()) + " entries under " + dir.string();
    if (done == 0) return s;
    if (done > 5)
        return s + " before the failure, from " + quoted(a.entries()[0].name) + " to " +
               quoted(a.entries()[done - 1].name);
    s += " before the failure: ";
    for (std::size_t i = 0; i < done; ++i) s += (i > 0 ? ", " : "") + quoted(a.entries()[i].name);
    return s;
}

struct UnpackArguments {
    std::filesystem::path dir = ".";
    std::vector<std::string_view> positional;
};

const crystals::OptionRow<UnpackArguments> kUnpackOptions[] = {
    {nullptr, 'C', "DIR", "Unpack under DIR (default: the current folder).",
     [](UnpackArguments& u, std::string_view v, const std::string&) { u.dir = v; }},
};

}  // namespace

std::string unpackOptionHelp() {
    return crystals::optionHelp(kUnpackOptions);
}

int runUnpack(Args args) {
    const UnpackArguments u =
        parseArguments(kUnpackOptions, args,
                       [](UnpackArguments& to, std::string_view a) { to.positional.push_back(a); });
    const std::filesystem::path& dir = u.dir;
    const std::vector<std::string_view>& pos = u.positional;
    if (pos.size() != 1) throw UsageError("expected one ARCHIVE");
    const res::Archive a = openArchive(pos[0]);
    const auto refuse = [&](std::size_t i, const std::string& why) {
        const std::string_view name = a.entries()[i].name;
        return res::Error(
            a.label() + ": entry " + std::to_string(a.tableIndex(i)) + ", byte " +
            std::to_string(name.data() - reinterpret_cast<const char*>(a.bytes().data())) +
            ": refusing to unpack " + quoted(name) + ": " + why);
    };
    for (std::size_t i = 0; i < a.entries().size(); ++i)
        if (const std::string why = res::entryNameProblem(a.entries()[i].name); !why.empty())
            throw refuse(i, why);
    {
        UnpackTree existing(dir, false);
        for (std::size_t i = 0; i < a.entries().size(); ++i) {
            try {
                existing.check(a.entries()[i].name);
            } catch (const res::Error& e) {
                throw refuse(i, std::string(e.what()) + "; nothing was written");
            }
        }
    }
    std::size_t done = 0;
    try {
        UnpackTree tree(dir, true);
        for (; done < a.entries().size(); ++done)
            tree.write(a.entries()[done].name,
                       [&](int fd, const std::string& label) { copyEntry(a, done, fd, label); });
    } catch (const std::exception& e) {
        std::fprintf(stderr, "resgen: %s\nresgen: %s\n", e.what(), progress(a, done, dir).c_str());
        return exitData;
    }
    return 0;
}

}  // namespace resgen
