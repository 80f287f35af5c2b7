// The Slurm job array of docs/rendering.md, read from the document and made small by the docs
// test's own substitutions (tests/docs/doc_tables.cpp), submitted to a one-node Slurm of the
// test's own (slurm_cluster.hpp) with `sbatch --array ... --wait`: its pieces' frames are byte
// for byte those of one run of the whole range, and a task that fails fails the submission.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "doc_examples.hpp"
#include "doc_tables.hpp"
#include "slurm_cluster.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
namespace t = crystals::test;
using namespace crystals::docs;

namespace {

constexpr std::string_view kDocument = "docs/rendering.md";
constexpr std::string_view kPieceScript = "render-piece.sh";
constexpr int kPieces = 3;             // tasks 0-2 of the array
constexpr double kJobSeconds = 120.0;  // sbatch --wait, all tasks
constexpr int kUsageStatus = 2;        // crystals' exit status for a bad option

struct FarmScripts {
    std::string piece, job;  // render-piece.sh and the Slurm job script, substituted
    int framesPerPiece = 0;  // its `--frames N`, after the substitutions
};

// The piece script (the block starting "# render-piece.sh") and the job script (the block
// marked "# run by tests/farm") of the document, with the docs test's substitutions.
FarmScripts readFarmScripts() {
    const Document doc = parseMarkdown(t::readFile(fs::path(CRYSTALS_SOURCE_DIR) / kDocument));
    const Block *piece = nullptr, *job = nullptr;
    for (const Block& b : doc.blocks) {
        if (b.body.starts_with("# " + std::string(kPieceScript))) piece = &b;
        if (b.runBy == "tests/farm") job = &b;
    }
    if (!piece || !job) {
        ADD_FAILURE() << kDocument << " has no "
                      << (piece ? "block marked \"# run by tests/farm\""
                                : "block starting \"# render-piece.sh\"");
        return {};
    }
    EXPECT_NE(job->body.find(kPieceScript), std::string::npos)
        << kDocument << ":" << job->line << ": the job script does not run " << kPieceScript;
    std::vector<bool> used;
    std::vector<std::string> applied;
    FarmScripts scripts{substitute(kDocument, piece->body, used, applied),
                        substitute(kDocument, job->body, used, applied)};
    std::smatch frames;
    if (std::regex_search(scripts.piece, frames, std::regex("--frames ([0-9]+)")))
        scripts.framesPerPiece = std::stoi(frames[1]);
    EXPECT_GT(scripts.framesPerPiece, 0) << "no --frames N in " << kPieceScript;
    return scripts;
}

void writeFile(const fs::path& path, const std::string& text,
               fs::perms perms = fs::perms::owner_read | fs::perms::owner_write) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    fs::permissions(path, perms);
}

// PATH with `bin` first: the job's crystals.
std::string pathWith(const fs::path& bin) {
    const char* inherited = std::getenv("PATH");
    return bin.string() + ":" + (inherited ? inherited : "/usr/bin:/bin");
}

// The files of a folder, by name, with their contents.
std::map<std::string, std::string> filesIn(const fs::path& dir) {
    std::map<std::string, std::string> files;
    if (fs::is_directory(dir))
        for (const fs::directory_entry& e : fs::directory_iterator(dir))
            files[e.path().filename().string()] = t::readFile(e.path());
    return files;
}

std::string frameName(int frame) {
    char name[32];
    std::snprintf(name, sizeof name, "f-%04d.png", frame);
    return name;
}

class SlurmJobArray : public testing::Test {
  public:
    static void SetUpTestSuite() {
        folder = std::make_unique<t::TempDir>();
        cluster = std::make_unique<t::OneNodeSlurm>(folder->path());
    }
    static void TearDownTestSuite() {
        cluster.reset();
        folder.reset();
    }

  protected:
    void SetUp() override {
        ASSERT_TRUE(cluster) << "the cluster's set-up threw (see above)";
        if (!cluster->skipReason().empty()) GTEST_SKIP() << cluster->skipReason();
        ASSERT_TRUE(cluster->failure().empty()) << cluster->failure();
        scripts_ = readFarmScripts();
        ASSERT_FALSE(testing::Test::HasFailure());
    }

    // `sbatch --array=0-(kPieces-1) --wait` of the job script in a folder of its own, with the
    // piece script beside it and `crystals` (the wrapper `crystals` of `bin`) on the job's PATH.
    // The exit status; each task's output is in DIR/log/slurm-TASK.out.
    int submit(const fs::path& dir, const std::string& crystalsWrapper) {
        writeFile(dir / "bin" / "crystals", crystalsWrapper, fs::perms::owner_all);
        writeFile(dir / kPieceScript, scripts_.piece);
        writeFile(dir / "render.sh", scripts_.job);
        fs::create_directories(dir / "log");
        auto env = cluster->clientEnv();
        env["PATH"] = pathWith(dir / "bin");
        return t::run({"sbatch", "--quiet", "--wait", "--array=0-" + std::to_string(kPieces - 1),
                       "--output=" + (dir / "log" / "slurm-%a.out").string(), "render.sh"},
                      {.cwd = dir, .log = dir / "log" / "sbatch.log", .env = env}, kJobSeconds);
    }
    static std::string taskLog(const fs::path& dir, int task) {
        return t::readFile(dir / "log" / ("slurm-" + std::to_string(task) + ".out"));
    }

    static std::unique_ptr<t::TempDir> folder;
    static std::unique_ptr<t::OneNodeSlurm> cluster;
    FarmScripts scripts_;
};

std::unique_ptr<t::TempDir> SlurmJobArray::folder;
std::unique_ptr<t::OneNodeSlurm> SlurmJobArray::cluster;

// The built crystals, always under --validate: a validation message is exit status 3.
const std::string kCrystals = "#!/bin/sh\nexec '" CRYSTALS_BIN "' --validate \"$@\"\n";

TEST_F(SlurmJobArray, PiecesAreByteIdenticalToOneRunOfTheWholeRange) {
    const fs::path farm = folder->path() / "farm";
    const int status = submit(farm, kCrystals);
    ASSERT_EQ(status, 0) << "sbatch: " << t::readFile(farm / "log" / "sbatch.log")
                         << "task 0: " << taskLog(farm, 0);

    // The whole range: the same piece script as piece 0, with all the frames.
    const fs::path whole = folder->path() / "whole";
    const int total = kPieces * scripts_.framesPerPiece;
    writeFile(whole / "bin" / "crystals", kCrystals, fs::perms::owner_all);
    writeFile(whole / kPieceScript,
              std::regex_replace(scripts_.piece, std::regex("--frames [0-9]+"),
                                 "--frames " + std::to_string(total)));
    ASSERT_EQ(t::run({"sh", std::string(kPieceScript)},
                     {.cwd = whole,
                      .log = whole / "run.log",
                      .env = {{"PIECE", "0"}, {"PATH", pathWith(whole / "bin")}}},
                     kJobSeconds),
              0)
        << t::readFile(whole / "run.log");

    const auto pieces = filesIn(farm / "frames"), one = filesIn(whole / "frames");
    ASSERT_EQ(one.size(), size_t(total));
    for (int frame = 0; frame < total; ++frame) {
        const std::string name = frameName(frame);
        ASSERT_TRUE(one.contains(name)) << name;
        ASSERT_TRUE(pieces.contains(name))
            << "no " << name << " from task " << frame / scripts_.framesPerPiece;
        EXPECT_TRUE(pieces.at(name) == one.at(name)) << name << " differs from the one run's";
    }
    EXPECT_EQ(pieces.size(), one.size()) << "the pieces wrote other files";
}

TEST_F(SlurmJobArray, AFailingTaskFailsTheSubmission) {
    // Task 1 runs crystals with an option it does not have; tasks 0 and 2 run as written.
    const std::string failing =
        "#!/bin/sh\n[ \"$SLURM_ARRAY_TASK_ID\" = 1 ] && "
        "set -- --no-such-option \"$@\"\n"
        "exec '" CRYSTALS_BIN "' --validate \"$@\"\n";
    const fs::path farm = folder->path() / "failing";
    EXPECT_EQ(submit(farm, failing), kUsageStatus)
        << "sbatch --wait is to exit with the failed task's status; "
        << t::readFile(farm / "log" / "sbatch.log");
    EXPECT_NE(taskLog(farm, 1).find("unknown option \"--no-such-option\""), std::string::npos)
        << "task 1: " << taskLog(farm, 1);
    const auto frames = filesIn(farm / "frames");
    for (int task = 0; task < kPieces; ++task)
        for (int k = 0; k < scripts_.framesPerPiece; ++k) {
            const std::string name = frameName(task * scripts_.framesPerPiece + k);
            EXPECT_EQ(frames.contains(name), task != 1)
                << name << ", task " << task << ": " << taskLog(farm, task);
        }
}

}  // namespace
