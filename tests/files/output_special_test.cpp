// files::Output on what a rename would destroy: a FIFO and a device are written in place, "-"
// and the names of our descriptors (/dev/fd/N, /proc/self/fd/N) through the descriptor; none
// of them is replaced, and a video's replacing() output refuses them. Replacement inside a
// folder descriptor (resgen unpack) replaces a link at the name instead of following it.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "files/descriptor_name.hpp"
#include "files/error.hpp"
#include "files/output.hpp"
#include "support.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace filestest;
using Names = std::vector<std::string>;
using Kind = files::Destination::Kind;

std::string drain(int fd) {
    std::string got;
    char buffer[256];
    for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) got.append(buffer, n);
    return got;
}

struct Pipe {
    int read = -1, write = -1;
    Pipe() {
        int fds[2];
        EXPECT_EQ(::pipe2(fds, O_CLOEXEC), 0) << std::strerror(errno);
        read = fds[0];
        write = fds[1];
    }
    ~Pipe() {
        ::close(read);
        if (write >= 0) ::close(write);
    }
};

TEST(SpecialOutput, FifoIsWrittenInPlace) {
    crystals::test::TempDir dir;
    const fs::path fifo = dir / "fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
    const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);  // first
    ASSERT_GE(reader, 0) << std::strerror(errno);
    files::Output out(fifo);
    EXPECT_EQ(out.kind(), Kind::inPlace);
    EXPECT_TRUE(out.temporary().empty());
    out.write(bytes("through the FIFO"));
    out.commit();
    EXPECT_EQ(drain(reader), "through the FIFO");
    ::close(reader);
    EXPECT_EQ(fs::symlink_status(fifo).type(), fs::file_type::fifo);
    EXPECT_EQ(namesIn(dir.path()), Names{"fifo"});
}

TEST(SpecialOutput, DevNullIsWrittenInPlace) {
    files::Output out("/dev/null");
    EXPECT_EQ(out.kind(), Kind::inPlace);
    out.write(bytes("discarded"));
    out.commit();
    EXPECT_EQ(fs::symlink_status("/dev/null").type(), fs::file_type::character);
}

TEST(SpecialOutput, DevFullWriteFailsNamingTheDevice) {
    files::Output out("/dev/full");
    try {
        out.write(bytes("x"));
        ADD_FAILURE() << "a write to /dev/full succeeded";
    } catch (const files::Error& e) {
        EXPECT_EQ(std::string(e.what()), "/dev/full: write failed: No space left on device");
        EXPECT_EQ(e.cause(), "No space left on device");
    }
}

TEST(SpecialOutput, DevFdNIsWrittenThroughTheDescriptor) {
    Pipe pipe;
    for (const std::string prefix : {"/dev/fd/", "/proc/self/fd/"}) {
        const std::string name = prefix + std::to_string(pipe.write);
        files::Output out(name);
        EXPECT_EQ(out.kind(), Kind::descriptor);
        EXPECT_EQ(out.fd(), pipe.write);
        EXPECT_EQ(out.label(), name);
        out.write(bytes(prefix));
        out.commit();
        EXPECT_GE(::fcntl(pipe.write, F_GETFD), 0) << "our descriptor was closed";
    }
    ::close(pipe.write);
    pipe.write = -1;
    EXPECT_EQ(drain(pipe.read), "/dev/fd//proc/self/fd/");
}

TEST(SpecialOutput, DescriptorMustBeOpenForWriting) {
    Pipe pipe;
    const std::string reading = "/dev/fd/" + std::to_string(pipe.read);
    try {
        files::Output out(reading);
        ADD_FAILURE() << "the read end was taken as an output";
    } catch (const files::Error& e) {
        EXPECT_EQ(std::string(e.what()), reading + ": descriptor " + std::to_string(pipe.read) +
                                             " is open for reading only");
    }
    try {
        files::Output out("/proc/self/fd/987");
        ADD_FAILURE() << "a closed descriptor was taken as an output";
    } catch (const files::Error& e) {
        EXPECT_EQ(std::string(e.what()), "/proc/self/fd/987: descriptor 987 is not open");
    }
}

TEST(SpecialOutput, DashIsStandardOutput) {
    Pipe pipe;
    const int status = filestest::inChild([&] {
        if (::dup2(pipe.write, STDOUT_FILENO) < 0) return 3;
        files::Output out("-");
        if (out.kind() != Kind::descriptor || out.label() != "standard output") return 4;
        out.write(bytes("on standard output"));
        out.commit();
        return 0;
    });
    EXPECT_EQ(status, 0);
    ::close(pipe.write);
    pipe.write = -1;
    EXPECT_EQ(drain(pipe.read), "on standard output");
}

TEST(SpecialOutput, DescriptorNameSyntax) {
    EXPECT_EQ(files::namedDescriptor("-"), 1);
    EXPECT_EQ(files::namedDescriptor("/dev/stdout"), 1);
    EXPECT_EQ(files::namedDescriptor("/dev/stderr"), 2);
    EXPECT_EQ(files::namedDescriptor("/dev/fd/12"), 12);
    EXPECT_EQ(files::namedDescriptor("/proc/self/fd/0"), 0);
    for (const char* other :
         {"--", "/dev/fd/", "/dev/fd/1x", "/dev/fd/-1", "dev/stdout", "/proc/1/fd/1", "/dev/null"})
        EXPECT_EQ(files::namedDescriptor(other), std::nullopt) << other;
}

TEST(SpecialOutput, ReplacingRefusesWhatItWouldReplace) {
    crystals::test::TempDir dir;
    const fs::path fifo = dir / "fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
    for (const fs::path& path : {fifo, fs::path("/dev/null"), fs::path("/dev/stdout")}) {
        try {
            files::Output out = files::Output::replacing(path);
            ADD_FAILURE() << path << " was to be replaced";
        } catch (const files::Error& e) {
            EXPECT_EQ(
                std::string(e.what()),
                path.string() +
                    ": not a regular file: refusing to replace it with one (write it in place)");
        }
    }
    EXPECT_EQ(namesIn(dir.path()), Names{"fifo"});
    files::Output file = files::Output::replacing(dir / "video.mp4");
    EXPECT_EQ(file.temporary().parent_path(), dir.path());
}

TEST(SpecialOutput, ReplacementInAFolderReplacesALinkAtTheName) {
    crystals::test::TempDir dir;
    filestest::writeAll(dir / "outside", "not to be written through");
    fs::create_directory(dir / "tree");
    fs::create_symlink(dir / "outside", dir / "tree/entry");
    files::FileDescriptor folder(
        ::open((dir / "tree").c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    ASSERT_TRUE(folder);
    files::Replacement file("entry", (dir / "tree/entry").string(), folder.get());
    ASSERT_EQ(::write(file.fd(), "new", 3), 3);
    file.commit();
    EXPECT_FALSE(fs::is_symlink(dir / "tree/entry"));
    EXPECT_EQ(readAll(dir / "tree/entry"), "new");
    EXPECT_EQ(readAll(dir / "outside"), "not to be written through");
    EXPECT_EQ(namesIn(dir / "tree"), Names{"entry"});
}

}  // namespace
