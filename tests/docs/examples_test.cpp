// Every command example of README.md and docs/*.md, run as written (tests/docs/README.md): one
// test per document; each fenced shell block in a temporary folder of its own, its commands in
// order, with the freshly built crystals (always under --validate), resgen and resread first on
// PATH, on a display of the tests' own. A command that exits non-zero or prints a validation
// message fails the test, naming the document, the line, the command and its output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "doc_examples.hpp"
#include "doc_tables.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"
#include "test_display.hpp"

namespace fs = std::filesystem;
namespace t = crystals::test;
using namespace crystals::docs;

namespace {

const fs::path kSource = CRYSTALS_SOURCE_DIR;
// Each command's limit. coreutils' timeout signals its whole process group, so that the
// programs a command starts (parallel's crystals) end with it; exit status 124 then.
constexpr int kCommandSeconds = 120;
constexpr int kTimedOut = 124;

void writeFile(const fs::path& path, std::string_view text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

// README.md, then docs/*.md by name: paths relative to the repository.
std::vector<std::string> documents() {
    std::vector<std::string> docs;
    for (const fs::directory_entry& e : fs::directory_iterator(kSource / "docs"))
        if (e.path().extension() == ".md") docs.push_back("docs/" + e.path().filename().string());
    std::sort(docs.begin(), docs.end());
    docs.insert(docs.begin(), "README.md");
    return docs;
}

// The programs the examples call: crystals (always with --validate), resgen and resread.
class Tools {
  public:
    Tools() : bin_(dir_ / "bin") {
        fs::create_directories(bin_);
        writeFile(bin_ / "crystals", "#!/bin/sh\nexec '" CRYSTALS_BIN "' --validate \"$@\"\n");
        fs::permissions(bin_ / "crystals", fs::perms::owner_all);
        fs::create_symlink(RESGEN_BIN, bin_ / "resgen");
        fs::create_symlink(RESREAD_BIN, bin_ / "resread");
    }
    std::string path() const {
        const char* inherited = std::getenv("PATH");
        return bin_.string() + ":" + (inherited ? inherited : "/usr/bin:/bin");
    }

  private:
    t::TempDir dir_{t::TempDir::OnFailure::remove};
    fs::path bin_;
};

std::unique_ptr<Tools> tools;
std::unique_ptr<t::TestDisplay> display;

const NeverRun* neverRunFor(const std::string& program) {
    const std::string last = fs::path(program).filename().string();
    for (const NeverRun& n : neverRun())
        if (program == n.program ||
            (n.program.find('/') == std::string_view::npos && last == n.program))
            return &n;
    return nullptr;
}

const KnownFailure* knownFailureFor(const std::string& doc, const std::string& command) {
    for (const KnownFailure& k : knownFailures())
        if (k.document == doc && command.starts_with(k.commandStart)) return &k;
    return nullptr;
}

// A line the validation layer sent at warning or error level (the log's format).
bool hasValidationMessage(const std::string& output) {
    return output.find("[warning] vulkan: ") != std::string::npos ||
           output.find("[error] vulkan: ") != std::string::npos;
}

// The last `count` lines of `text`.
std::string lastLines(const std::string& text, size_t count) {
    size_t start = text.size();
    if (start > 0 && text.back() == '\n') --start;  // the last line's own newline
    for (size_t n = 0; n < count; ++n) {
        if (start == 0) return text;
        start = text.rfind('\n', start - 1);
        if (start == std::string::npos) return text;
    }
    return text.substr(start + 1);
}

class DocExamples : public testing::TestWithParam<std::string> {
  public:
    static void SetUpTestSuite() {
        tools = std::make_unique<Tools>();
        display = std::make_unique<t::TestDisplay>();
    }
    static void TearDownTestSuite() {
        display.reset();
        tools.reset();
    }

  protected:
    void SetUp() override {
        doc_ = GetParam();
        parsed_ = parseMarkdown(t::readFile(kSource / doc_));
        used_.assign(substitutions().size(), false);
    }
    void runBlock(const Block& block);
    void runCommand(const Block& block, const Command& command, const fs::path& root);
    std::string substituted(const std::string& command, std::vector<std::string>& applied);
    void writeFixtures(const fs::path& work);
    void checkCounts();

    std::string doc_;
    Document parsed_;
    std::vector<bool> used_;  // per substitution
    std::string ranText_;     // every command run, as written, for the fixtures' check
    int run_ = 0, skipped_ = 0;
};

std::string DocExamples::substituted(const std::string& command,
                                     std::vector<std::string>& applied) {
    return substitute(doc_, command, used_, applied);
}

void DocExamples::writeFixtures(const fs::path& work) {
    for (const Fixture& f : fixtures()) {
        if (f.document != doc_) continue;
        const fs::path target = work / f.path;
        if (f.source == Fixture::Source::text) writeFile(target, f.content);
        if (f.source == Fixture::Source::sourceFolder)
            fs::copy(kSource / f.content, target, fs::copy_options::recursive);
        if (f.source == Fixture::Source::documentBlock) {
            const auto block =
                std::find_if(parsed_.blocks.begin(), parsed_.blocks.end(),
                             [&](const Block& b) { return b.language == f.content; });
            if (block == parsed_.blocks.end())
                ADD_FAILURE() << doc_ << ": the fixture " << f.path << " is its first " << f.content
                              << " block, and it has none";
            else
                writeFile(target, block->body);
        }
    }
}

void DocExamples::runCommand(const Block& block, const Command& command, const fs::path& root) {
    const std::string where = doc_ + ":" + std::to_string(command.line);
    if (const NeverRun* never = neverRunFor(programOf(command.text))) {
        std::printf("%s: not run (%s): %s\n", where.c_str(), std::string(never->reason).c_str(),
                    command.text.c_str());
        ++skipped_;
        return;
    }
    if (programOf(command.text).starts_with("scripts/")) {
        ADD_FAILURE() << where << ": " << command.text << "\n  a script of the repository: add it "
                      << "to the table of programs never run (tests/docs/doc_tables.cpp), with why";
        ++skipped_;
        return;
    }
    std::vector<std::string> applied;
    const std::string text = substituted(command.text, applied);
    const fs::path log = root / "output.log";
    const auto start = std::chrono::steady_clock::now();
    const int status =
        t::run({"timeout", "-k", "5", std::to_string(kCommandSeconds),
                block.language == "sh" ? "sh" : "bash", "-c", text},
               {.cwd = root / "work",
                .log = log,
                .env = {{"PATH", tools->path()}, {"HOME", (root / "home").string()}}},
               kCommandSeconds + 30.0);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++run_;
    ranText_ += command.text + "\n";
    const std::string output = t::readFile(log);
    const bool failed = status != 0 || hasValidationMessage(output);
    std::string report = where + ": $ " + text + "\n";
    if (text != command.text) report += "  (as written: " + command.text + ")\n";
    for (const std::string& why : applied) report += "  (substituted: " + why + ")\n";
    char ending[96];
    std::snprintf(ending, sizeof ending, "  exit status %d after %.1f s%s\n", status, seconds,
                  status == kTimedOut            ? ", killed at the time limit"
                  : hasValidationMessage(output) ? ", with a validation message"
                                                 : "");
    report += ending + lastLines(output, 40);
    const KnownFailure* known = knownFailureFor(doc_, command.text);
    if (known && failed)
        std::printf("KNOWN FAILURE (%s), does not fail the test:\n%s\n",
                    std::string(known->why).c_str(), report.c_str());
    else if (known)
        ADD_FAILURE() << where << ": runs now, though listed as a known failure (" << known->why
                      << "): remove its entry from tests/docs/doc_tables.cpp\n"
                      << report;
    else if (failed)
        ADD_FAILURE() << report;
    else
        std::printf("ran: %s", report.c_str());
}

void DocExamples::runBlock(const Block& block) {
    if (!block.runBy.empty() && !fs::is_directory(kSource / block.runBy))
        ADD_FAILURE() << doc_ << ":" << block.line << ": the block is marked as run by "
                      << block.runBy << ", which is not a folder of the repository";
    if (!block.skipReason.empty()) {
        const int count = isShellLanguage(block.language) ? int(block.commands.size()) : 1;
        std::printf("%s:%d: %s block not run (%s)\n", doc_.c_str(), block.line,
                    block.language.c_str(), block.skipReason.c_str());
        skipped_ += count;
        return;
    }
    if (block.commands.empty()) return;
    t::TempDir root;
    fs::create_directories(root / "work");
    fs::create_directories(root / "home");
    writeFixtures(root / "work");
    for (const Command& c : block.commands) runCommand(block, c, root.path());
}

void DocExamples::checkCounts() {
    std::printf("%s: %d commands run, %d not run\n", doc_.c_str(), run_, skipped_);
    for (size_t i = 0; i < substitutions().size(); ++i)
        if (substitutions()[i].document == doc_ && !used_[i])
            ADD_FAILURE() << doc_ << ": the substitution of \"" << substitutions()[i].from
                          << "\" matches no command it runs: remove it from doc_tables.cpp";
    for (const Fixture& f : fixtures())
        if (f.document == doc_ && ranText_.find(f.path) == std::string::npos)
            ADD_FAILURE() << doc_ << ": the fixture " << f.path << " is named by no command it "
                          << "runs: remove it from doc_tables.cpp";
    for (const ExpectedCount& e : expectedCounts()) {
        if (e.document != doc_) continue;
        EXPECT_TRUE(run_ == e.run && skipped_ == e.skipped)
            << doc_ << " shows " << run_ << " commands run and " << skipped_ << " not run; "
            << "tests/docs/doc_tables.cpp expects " << e.run << " and " << e.skipped
            << ": an example has stopped running, or the table is to be updated with the "
            << "document";
        return;
    }
    ADD_FAILURE() << doc_ << " is not in the expected counts of tests/docs/doc_tables.cpp: add "
                  << "{\"" << doc_ << "\", " << run_ << ", " << skipped_ << "}";
}

TEST_P(DocExamples, EveryCommandRuns) {
    for (const std::string& problem : parsed_.problems)
        ADD_FAILURE() << doc_ << ":" << problem.substr(5);  // "line N: ..." -> ":N: ..."
    for (const Block& block : parsed_.blocks) runBlock(block);
    checkCounts();
}

INSTANTIATE_TEST_SUITE_P(Docs, DocExamples, testing::ValuesIn(documents()),
                         [](const testing::TestParamInfo<std::string>& info) {
                             std::string name = info.param;
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

// Each table entry names a document that exists: one left behind by a renamed document is
// a check that no longer runs.
TEST(DocTables, EveryEntryNamesADocument) {
    const std::vector<std::string> docs = documents();
    const auto exists = [&](std::string_view d) {
        return std::find(docs.begin(), docs.end(), d) != docs.end();
    };
    for (const ExpectedCount& e : expectedCounts()) EXPECT_TRUE(exists(e.document)) << e.document;
    for (const Substitution& s : substitutions()) EXPECT_TRUE(exists(s.document)) << s.document;
    for (const Fixture& f : fixtures()) EXPECT_TRUE(exists(f.document)) << f.document;
    for (const KnownFailure& k : knownFailures()) EXPECT_TRUE(exists(k.document)) << k.document;
}

}  // namespace
