// The temporaries of files::Replacement after a killed writer: a live writer's temporary is
// locked and never swept; one whose writer was killed (SIGKILL, so no destructor ran) is
// removed; the sweep touches only the temporaries of the destinations it is given.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <vector>

#include "files/replacement.hpp"
#include "files/temporary_sweep.hpp"
#include "support.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using filestest::namesIn;

namespace {

class Sweep : public testing::Test {
  protected:
    crystals::test::TempDir temp_;
    const fs::path dir_ = temp_.path();
};

// Whether a lock on `path` can be taken now, from a descriptor of its own.
bool lockable(const fs::path& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return false;
    const bool taken = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
    ::close(fd);
    return taken;
}

// A writer killed half-way: its temporary of `destination` stays behind, unlocked.
void killedWriter(const fs::path& destination) {
    ASSERT_EQ(filestest::inChild([&] {
                  files::Replacement r(destination, destination.string());
                  if (::write(r.fd(), "half", 4) != 4) return 1;
                  ::raise(SIGKILL);
                  return 0;
              }),
              -1);
}

TEST_F(Sweep, ALiveWritersTemporaryIsLockedAndLeft) {
    const fs::path destination = dir_ / "f-0001.png";
    files::Replacement live(destination, destination.string());
    const fs::path temporary = dir_ / live.temporary().filename();
    ASSERT_TRUE(fs::exists(temporary));
    EXPECT_FALSE(lockable(temporary));
    const std::vector<fs::path> destinations = {destination};
    const files::TemporarySweep sweep = files::sweepTemporaries(destinations);
    EXPECT_EQ(sweep.removed, 0u);
    EXPECT_EQ(sweep.held, 1u);
    EXPECT_TRUE(fs::exists(temporary));
    live.commit();
    EXPECT_EQ(namesIn(dir_), std::vector<std::string>{"f-0001.png"});
}

TEST_F(Sweep, AKilledWritersTemporaryIsRemoved) {
    const fs::path destination = dir_ / "f-0002.png";
    killedWriter(destination);
    const std::vector<std::string> left = namesIn(dir_);
    ASSERT_EQ(left.size(), 1u);
    EXPECT_TRUE(left[0].starts_with(".f-0002.png.tmp-")) << left[0];
    EXPECT_TRUE(lockable(dir_ / left[0]));
    const std::vector<fs::path> destinations = {destination};
    const files::TemporarySweep sweep = files::sweepTemporaries(destinations);
    EXPECT_EQ(sweep.removed, 1u);
    EXPECT_EQ(sweep.held, 0u);
    EXPECT_TRUE(namesIn(dir_).empty());
}

TEST_F(Sweep, OnlyTheDestinationsOwnTemporariesAreTouched) {
    killedWriter(dir_ / "f-0003.png");
    killedWriter(dir_ / "f-0004.png");
    filestest::writeAll(dir_ / "f-0003.png", "a frame");
    filestest::writeAll(dir_ / ".f-0003.png.tmp", "not a temporary of ours: no dash");
    const std::vector<fs::path> destinations = {dir_ / "f-0003.png"};
    const files::TemporarySweep sweep = files::sweepTemporaries(destinations);
    EXPECT_EQ(sweep.removed, 1u);
    const std::vector<std::string> left = namesIn(dir_);
    ASSERT_EQ(left.size(), 3u);
    EXPECT_EQ(left[0], ".f-0003.png.tmp");
    EXPECT_TRUE(left[1].starts_with(".f-0004.png.tmp-")) << left[1];
    EXPECT_EQ(left[2], "f-0003.png");
}

}  // namespace
