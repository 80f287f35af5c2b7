// Where archives and extracted entries go: the files layer's one output policy
// (files/destination.hpp; docs/architecture.md#file-outputs). Standard output when -o is
// absent or "-", another descriptor of ours when named (/dev/stdout, /dev/fd/N); a new or
// regular file replaced atomically, a symbolic link's target so; a device or FIFO in place.
// Binary data is never written to a terminal.
#include <unistd.h>

#include "cli.hpp"
#include "files/output.hpp"

namespace resgen {

void writeOutput(const std::optional<std::filesystem::path>& out,
                 const std::function<void(int fd, const std::string& label)>& write) {
    files::Output file(out.value_or("-"));
    if (file.kind() != files::Destination::Kind::replaced && file.isTerminal())
        throw UsageError(
            "refusing to write binary data to a terminal: redirect standard "
            "output or pass -o FILE");
    write(file.fd(), file.label());
    file.commit();
}

}  // namespace resgen
