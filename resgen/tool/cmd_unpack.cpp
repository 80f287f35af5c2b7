// resgen unpack ARCHIVE [-C DIR]: every entry as a file under DIR. All names are checked
// before the first file is written.
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>

#include "cli.hpp"
#include "entry_copy.hpp"
#include "res/archive.hpp"
#include "res/io.hpp"

namespace resgen {
namespace {

// Why `name` cannot be written under a folder, or an empty string if it can.
std::string unsafeReason(std::string_view name) {
    if (name.front() == '/') return "an absolute name";
    if (name.back() == '/') return "a name ending in '/' (a folder, not a file)";
    for (std::size_t begin = 0; begin <= name.size();) {
        std::size_t end = name.find('/', begin);
        if (end == std::string_view::npos) end = name.size();
        if (name.substr(begin, end - begin) == "..") return "a name with a \"..\" component";
        begin = end + 1;
    }
    return {};
}

}  // namespace

int runUnpack(Args args) {
    std::filesystem::path dir = ".";
    std::vector<std::string_view> pos;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "-C") {
            if (i + 1 >= args.size()) throw UsageError("-C needs a value");
            dir = std::filesystem::path(args[++i]);
        } else if (args[i].size() > 1 && args[i][0] == '-') {
            throw UsageError("unknown option " + std::string(args[i]));
        } else {
            pos.push_back(args[i]);
        }
    }
    if (pos.size() != 1) throw UsageError("expected one ARCHIVE");
    const res::Archive a =
        res::Archive::open(std::filesystem::path(pos[0]), res::Archive::Check::structure);
    for (std::size_t i = 0; i < a.entries().size(); ++i) {
        const std::string_view name = a.entries()[i].name;
        if (const std::string why = unsafeReason(name); !why.empty())
            throw res::Error(
                a.label() + ": entry " + std::to_string(a.tableIndex(i)) + ", byte " +
                std::to_string(name.data() - reinterpret_cast<const char*>(a.bytes().data())) +
                ": refusing to unpack \"" + std::string(name) + "\": " + why);
    }
    for (std::size_t i = 0; i < a.entries().size(); ++i) {
        const std::filesystem::path target = dir / std::filesystem::path(a.entries()[i].name);
        std::filesystem::create_directories(target.parent_path());
        const int fd =
            ::open(target.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd < 0) throw res::Error(target.string() + ": cannot create: " + std::strerror(errno));
        res::FileDescriptor file(fd);
        try {
            copyEntry(a, i, file.get(), target.string());
            file.close(target.string());
        } catch (...) {
            ::unlink(target.c_str());  // no corrupt or partial file left behind
            throw;
        }
    }
    return 0;
}

}  // namespace resgen
