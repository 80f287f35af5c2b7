// The pipeline cache's file is a name crystals makes up (issue 31): a symbolic link planted at
// that name is neither read nor written through, and a cache folder that another user can
// write in is not used, with a warning.
#include <sys/stat.h>
#include <unistd.h>

#include "pipeline_cache_fixture.hpp"

namespace fs = std::filesystem;
using namespace crystals::test::cache;
using crystals::test::readFile;

namespace {

// A link at the cache's name, to a file of the user's: the run warns, leaves the user's file as
// it was, and replaces the link itself with a whole cache file.
TEST_F(PipelineCache, PlantedLinkIsReplacedNeverFollowed) {
    const fs::path file = firstRun();
    ASSERT_FALSE(file.empty());
    const fs::path victim = dir_ / "notes.txt";
    writeFile(victim, "the user's own text\n");
    fs::remove(file);
    fs::create_symlink(victim, file);

    const RunResult r = run();
    EXPECT_EQ(r.status, 0) << r.log;
    EXPECT_EQ(count(r.log, "[warning]"), 1u) << r.log;
    EXPECT_NE(r.log.find("pipeline cache \"" + file.string() +
                         "\" ignored (a new one is written at exit): a symbolic link"),
              std::string::npos)
        << r.log;
    EXPECT_EQ(readFile(victim), "the user's own text\n") << "the link's target is untouched";
    EXPECT_FALSE(fs::is_symlink(file)) << "the link itself was replaced";
    expectValid(file);
    EXPECT_EQ(filesIn(folder()).size(), 1u);
}

// A link to nothing (a target the link would create) is replaced the same way.
TEST_F(PipelineCache, DanglingLinkIsReplacedAndCreatesNothing) {
    const fs::path file = firstRun();
    ASSERT_FALSE(file.empty());
    const fs::path target = dir_ / "created-through-the-link";
    fs::remove(file);
    fs::create_symlink(target, file);

    const RunResult r = run();
    EXPECT_EQ(r.status, 0) << r.log;
    EXPECT_FALSE(fs::exists(fs::symlink_status(target))) << "nothing made at the link's target";
    EXPECT_FALSE(fs::is_symlink(file));
    expectValid(file);
}

// ssh's rule for ~/.ssh: a folder that others can write in may hold anything by the time the
// driver parses it. The cache is off (neither read nor written), the run goes on.
TEST_F(PipelineCache, FolderOthersCanWriteInTurnsItOff) {
    const fs::path file = firstRun();
    ASSERT_FALSE(file.empty());
    fs::remove(file);
    ASSERT_EQ(::chmod(folder().c_str(), 0777), 0);

    const RunResult r = run();
    EXPECT_EQ(r.status, 0) << r.log;
    EXPECT_EQ(count(r.log, "[warning]"), 1u) << r.log;
    EXPECT_NE(r.log.find("pipeline cache off: the folder \"" + folder().string() +
                         "\" is not trusted with files the driver parses: other users can "
                         "write in it (mode 0777"),
              std::string::npos)
        << r.log;
    EXPECT_TRUE(filesIn(folder()).empty()) << "nothing written there";
    EXPECT_TRUE(fs::exists(dir_ / "out.png")) << "the run itself went on";

    ASSERT_EQ(::chmod(folder().c_str(), 0700), 0);
    const RunResult again = run();
    EXPECT_EQ(count(again.log, "[warning]"), 0u) << again.log;
    EXPECT_EQ(filesIn(folder()).size(), 1u) << "a private folder is used again";
}

}  // namespace
