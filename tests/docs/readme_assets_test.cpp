// docs/usage.md's --assets table (the reference moved there from the README) against what
// --export-assets writes: every exported file is an entry the table names (a mesh or the vertex
// source by its path, a skybox face in its braces, a program by its NAME), so that a new built-in
// asset cannot be left out of it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

// The rows of the table that follows "`--assets ARCHIVE`" in docs/usage.md.
std::vector<std::string> assetRows() {
    std::ifstream in(fs::path(CRYSTALS_SOURCE_DIR) / "docs" / "usage.md");
    std::vector<std::string> rows;
    bool inList = false;
    for (std::string line; std::getline(in, line);) {
        if (line.find("- `--assets ARCHIVE`") == 0) inList = true;
        if (inList && line.rfind("| `", 0) == 0) rows.push_back(line);
        if (inList && !rows.empty() && line.rfind("|", 0) != 0) break;
    }
    return rows;
}

// Whether a row names `entry` (a path relative to the exported folder).
bool named(const std::vector<std::string>& rows, const std::string& entry) {
    const fs::path path(entry);
    for (const std::string& row : rows) {
        if (row.find("`" + entry + "`") != std::string::npos) return true;
        const std::string folder = path.parent_path().string(), stem = path.stem().string();
        if (folder == "programs" && row.find("`programs/NAME.") != std::string::npos) {
            const std::string name = stem.substr(0, stem.find('.'));
            if (row.find("`" + name + "`") != std::string::npos) return true;
        }
        const size_t braces = row.find("`" + folder + "/{");
        if (braces != std::string::npos) {
            const std::string list = row.substr(braces, row.find('}', braces) - braces);
            if (list.find(stem) != std::string::npos && path.extension() == ".png") return true;
        }
    }
    return false;
}

TEST(ReadmeAssets, TheTableNamesEveryExportedAsset) {
    const std::vector<std::string> rows = assetRows();
    ASSERT_GE(rows.size(), 4u) << "no --assets table found in docs/usage.md";
    crystals::test::TempDir dir;
    const fs::path out = dir.path() / "assets";
    ASSERT_EQ(crystals::test::run({CRYSTALS_BIN, "--export-assets", out.string()},
                                  {.log = dir.path() / "export.log"}),
              0)
        << crystals::test::readFile(dir.path() / "export.log");
    size_t files = 0;
    for (const auto& e : fs::recursive_directory_iterator(out)) {
        if (!e.is_regular_file()) continue;
        ++files;
        const std::string entry = fs::relative(e.path(), out).string();
        EXPECT_TRUE(named(rows, entry)) << entry << " is not in docs/usage.md's --assets table";
    }
    EXPECT_GT(files, 20u);
}

}  // namespace
