// The tests' process helper: a child past its time-out is killed and fails the test naming
// it; output, working folder and environment reach the child as asked.
#include "support/process.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include "support/temp_dir.hpp"

namespace t = crystals::test;

namespace {

TEST(Process, AHungChildIsKilledAndFailsTheTestNamingIt) {
    static int status = 0;  // EXPECT_NONFATAL_FAILURE's statement sees no locals
    EXPECT_NONFATAL_FAILURE(status = t::run({"sleep", "30"}, {}, 0.5),
                            "still running after 0.5 s, killed: sleep 30");
    EXPECT_EQ(status, t::kTimedOut);
}

TEST(Process, CaptureKeepsStdoutAndStderrApart) {
    const t::Captured c = t::capture({"sh", "-c", "echo out; echo err >&2; exit 3"});
    EXPECT_EQ(c.status, 3);
    EXPECT_EQ(c.out, "out\n");
    EXPECT_EQ(c.err, "err\n");
}

TEST(Process, WorkingFolderLogAndEnvironmentAreTheChilds) {
    const t::TempDir dir;
    setenv("CRYSTALS_PROCESS_TEST_GONE", "here", 1);
    const int status =
        t::run({"sh", "-c",
                "pwd; echo \"$CRYSTALS_PROCESS_TEST_SET/${CRYSTALS_PROCESS_TEST_GONE-unset}\""},
               {.cwd = dir.path(),
                .log = dir / "log.txt",
                .env = {{"CRYSTALS_PROCESS_TEST_SET", "set"},
                        {"CRYSTALS_PROCESS_TEST_GONE", std::nullopt}}});
    unsetenv("CRYSTALS_PROCESS_TEST_GONE");
    EXPECT_EQ(status, 0);
    EXPECT_EQ(t::readFile(dir / "log.txt"), dir.path().string() + "\nset/unset\n");
}

TEST(Process, AMissingProgramThrows) {
    EXPECT_THROW(t::spawn({"/nonexistent/program"}, {}), std::runtime_error);
}

}  // namespace
