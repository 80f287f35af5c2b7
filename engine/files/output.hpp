// One output file, opened for a destination path by the policy of files/destination.hpp and
// completed by commit(). Nothing is renamed to the final name, and nothing reported, before
// commit() ran after the last write and its fsync, close and rename succeeded: an Output that
// goes without commit() removes its temporary file, leaving any old file as it was.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "files/descriptor.hpp"
#include "files/destination.hpp"
#include "files/replacement.hpp"

namespace files {

class Output {
  public:
    // Opens the destination (a FIFO waits here for its reader); throws files::Error, or
    // crystals::Interrupted when a signal (core/interrupt_flag.hpp) ends that wait.
    explicit Output(const std::filesystem::path& path);
    explicit Output(Destination destination);
    // Only a destination that is replaced (a temporary file that another process may write by
    // name, as ffmpeg does); anything else is refused: "PATH: not a regular file: ...".
    static Output replacing(const std::filesystem::path& path);
    // A file whose name the program made up (a cache): the name itself is replaced, whatever
    // is there now. A symbolic link at that name is replaced by the new file, never followed:
    // the user-named outputs' policy (keep a link, replace its target) would let a planted
    // link choose which file the program overwrites.
    static Output ownFile(const std::filesystem::path& path);

    Output(Output&&) noexcept = default;
    Output& operator=(Output&&) noexcept = default;
    ~Output() = default;  // uncommitted: the temporary goes, an in-place file is closed

    int fd() const;
    const std::string& label() const { return destination_.label; }
    Destination::Kind kind() const { return destination_.kind; }
    // The file written, for Kind::replaced; empty otherwise.
    std::filesystem::path temporary() const;
    bool isTerminal() const;

    // All of `bytes`, retried on EINTR: "LABEL: write failed: ...". To anything but a regular
    // file (a pipe, a FIFO, a device), each write waits for room polling the interrupt flag:
    // crystals::Interrupted when a signal came.
    void write(std::span<const std::byte> bytes);
    // Replaced: fsync, close, rename; in place: close, checked; a descriptor stays open.
    void commit();

  private:
    Destination destination_;
    std::unique_ptr<Replacement> replacement_;  // Kind::replaced
    FileDescriptor inPlace_;                    // Kind::inPlace
    bool mayBlock_ = false;                     // not a regular file: write() polls
};

}  // namespace files
