// FileWatch: what hot reload polls once per frame.
#include "io/file_watch.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>

#include <fstream>

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("crystals-file-watch-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
}

void write(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

TEST(FileWatch, ReportsNothingUntilAFileChanges) {
    const fs::path a = scratch("a.frag"), b = scratch("b.frag");
    write(a, "one");
    write(b, "one");
    crystals::FileWatch watch;
    EXPECT_TRUE(watch.empty());
    watch.add(a.string());
    watch.add(b.string());
    watch.add(a.string());  // once
    EXPECT_FALSE(watch.empty());
    EXPECT_TRUE(watch.poll().empty());

    write(b, "two, longer");  // rewritten in place
    EXPECT_EQ(watch.poll(), std::vector<std::string>{b.string()});
    EXPECT_TRUE(watch.poll().empty()) << "each change is reported once";

    // Saved by rename, as editors do: a new inode.
    write(a.string() + ".tmp", "one");
    fs::rename(a.string() + ".tmp", a);
    EXPECT_EQ(watch.poll(), std::vector<std::string>{a.string()});
}

TEST(FileWatch, ADeletedFileCountsOnceAndAgainWhenItComesBack) {
    const fs::path a = scratch("gone.frag");
    write(a, "x");
    crystals::FileWatch watch;
    watch.add(a.string());
    fs::remove(a);
    EXPECT_EQ(watch.poll().size(), 1u);
    EXPECT_TRUE(watch.poll().empty());
    write(a, "back");
    EXPECT_EQ(watch.poll().size(), 1u);
    fs::remove_all(a.parent_path());
}

}  // namespace
