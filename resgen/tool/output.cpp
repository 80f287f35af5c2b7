// Where archives and extracted entries go: standard output or an atomically replaced file.
#include <unistd.h>

#include "cli.hpp"
#include "res/archive.hpp"
#include "res/io.hpp"

namespace resgen {

void writeOutput(const std::optional<std::filesystem::path>& out,
                 const std::function<void(int fd, const std::string& label)>& write) {
    if (!out) {
        if (::isatty(STDOUT_FILENO))
            throw UsageError(
                "refusing to write binary data to a terminal: redirect standard "
                "output or pass -o FILE");
        write(STDOUT_FILENO, "standard output");
        return;
    }
    res::AtomicOutput file(*out);
    write(file.fd(), out->string());
    file.commit();
}

}  // namespace resgen
