#include "app/checks/self_check.hpp"

#include <stdlib.h>

#include <cstdio>
#include <filesystem>
#include <optional>

#include "app/checks/child_run.hpp"
#include "app/checks/compare_outputs.hpp"
#include "app/checks/self_check_cases.hpp"
#include "cli/options.hpp"
#include "compare/report.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "files/error.hpp"
#include "files/read.hpp"
#include "res/archive.hpp"
#include "res/embedded/crystals_references.hpp"

namespace fs = std::filesystem;

namespace crystals {
namespace {

// The references: the archive embedded at build time, or a folder laid out like it.
class References {
  public:
    explicit References(const std::optional<std::string>& dir) : dir_(dir) {
        if (!dir_)
            archive_.emplace(
                res::Archive::view(res::embedded::crystals_references(), "embedded references"));
    }
    std::optional<std::vector<std::byte>> entry(const std::string& name) const {
        if (archive_) {
            const res::EntryView* e = archive_->find(name);
            if (!e) return std::nullopt;
            return std::vector<std::byte>(e->data.begin(), e->data.end());
        }
        if (!fs::exists(fs::path(*dir_) / name)) return std::nullopt;
        try {
            return files::readRegularFile(fs::path(*dir_) / name, uint64_t{1} << 30);
        } catch (const files::Error& e) {
            throw Error(std::string("--references: ") + e.what());
        }
    }
    std::string label() const { return dir_ ? *dir_ : "the references built in"; }

  private:
    std::optional<std::string> dir_;
    std::optional<res::Archive> archive_;
};

// A scratch folder for the renders and the references as files, removed at the end.
class Scratch {
  public:
    Scratch() {
        const char* base = std::getenv("TMPDIR");
        std::string pattern =
            std::string(base && *base ? base : "/tmp") + "/crystals-self-check-XXXXXX";
        if (!::mkdtemp(pattern.data())) throw Error("cannot create " + pattern);
        path_ = pattern;
        for (const char* sub : {"expected", "actual", "logs"}) fs::create_directory(path_ / sub);
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    const fs::path& path() const { return path_; }

  private:
    fs::path path_;
};

void writeBytes(const fs::path& path, const std::vector<std::byte>& bytes) {
    compare::writeFileBytes(path, bytes);
}

// Draws `args` into `out`; the failure's reason, or nothing.
std::optional<std::string> render(const Options& o, const std::vector<std::string>& args,
                                  const fs::path& out, const fs::path& log) {
    std::vector<std::string> all = {"--headless", "--size", "320x180", "--out", out.string()};
    if (o.gpu) all.insert(all.end(), {"--gpu", *o.gpu});
    if (o.validate) all.push_back("--validate");
    if (!o.pipelineCache) all.push_back("--no-pipeline-cache");
    all.insert(all.end(), args.begin(), args.end());
    const int status = runSelf(all, log);
    if (status == 0) return std::nullopt;
    return "the render failed (exit " + std::to_string(status) + "): " + lastLines(log, 3);
}

struct Check {
    const Options& o;
    const References& refs;
    const std::vector<ReferenceCase>& cases;
    const Scratch& scratch;
};

// Renders each stage of `c` in order and names the first that differs from its reference.
std::string firstDifferingStage(const Check& k, const ReferenceCase& c) {
    const std::vector<Stage> stages = stagesOf(c, k.cases);
    std::string order;
    for (const Stage& s : stages) order += (order.empty() ? "" : " -> ") + s.name;
    if (stages.size() == 1) return "stage: the scene differs (its only stage)";
    for (size_t i = 0; i < stages.size(); ++i) {
        const Stage& s = stages[i];
        if (i + 1 == stages.size())
            return "first differing stage: " + s.name + ", the last (" + order + ")";
        const std::string file = c.name + "." + s.name + ".png";
        const auto reference = k.refs.entry(s.reference);
        if (!reference) return "stage " + s.name + ": no reference " + s.reference;
        writeBytes(k.scratch.path() / "expected" / file, *reference);
        const fs::path actual = k.scratch.path() / "actual" / file;
        if (auto failed = render(k.o, s.args, actual, k.scratch.path() / "logs" / (file + ".log")))
            return "stage " + s.name + ": " + *failed;
        const compare::Pair pair{file, k.scratch.path() / "expected" / file, actual};
        if (compare::comparePair(pair, k.o.judgedBy()).verdict != compare::Verdict::Match)
            return "first differing stage: " + s.name + " (" + order + ")";
    }
    return {};
}

compare::Outcome checkCase(const Check& k, const ReferenceCase& c) {
    const std::string file = c.name + ".png";
    compare::Pair pair{file, std::nullopt, k.scratch.path() / "actual" / file};
    if (const auto reference = k.refs.entry(goldenEntry(c.name))) {
        pair.expected = k.scratch.path() / "expected" / file;
        writeBytes(*pair.expected, *reference);
    }
    if (auto failed =
            render(k.o, c.args, *pair.actual, k.scratch.path() / "logs" / (file + ".log"))) {
        compare::Outcome out;
        out.pair = pair;
        out.verdict = compare::Verdict::Differs;
        out.reason = *failed;
        out.pair.actual.reset();
        return out;
    }
    compare::Outcome out = compare::comparePair(pair, k.o.judgedBy());
    if (out.verdict == compare::Verdict::Differs) out.note = firstDifferingStage(k, c);
    return out;
}

std::string deviceOf(const compare::Outcome& o) {
    if (o.actual)
        for (const PngTextField& f : o.actual->text)
            if (f.key == "crystals.device") return f.value;
    return {};
}

// --list-stages: each stage of each case, its reference and its arguments.
int listStages(const std::vector<ReferenceCase>& cases) {
    for (const ReferenceCase& c : cases)
        for (const Stage& s : stagesOf(c, cases)) {
            std::string args;
            for (const std::string& a : s.args) args += " " + a;
            std::printf("%s %s %s%s\n", c.name.c_str(), s.name.c_str(), s.reference.c_str(),
                        args.c_str());
        }
    return 0;
}

}  // namespace

int runSelfCheck(const Options& o, const Log& log) {
    const References refs(o.referencesDir);
    const auto list = refs.entry("golden_cases.txt");
    if (!list) throw Error(refs.label() + ": no golden_cases.txt");
    const std::string text(reinterpret_cast<const char*>(list->data()), list->size());
    const std::vector<ReferenceCase> cases = parseReferenceCases(text, "golden_cases.txt");
    if (o.listStages) return listStages(cases);
    const Scratch scratch;
    CompareOutputs outputs(o, refs.label(), "this device");
    std::string device;
    for (const ReferenceCase& c : cases) {
        compare::Outcome outcome = checkCase({o, refs, cases, scratch}, c);
        if (device.empty()) device = deviceOf(outcome);
        outputs.add(std::move(outcome));
    }
    outputs.finish(log);
    const bool passed = outputs.failed() == 0;
    std::printf("self-check: %zu of %zu cases differ on %s (tolerance: %s): %s\n", outputs.failed(),
                outputs.count(), device.empty() ? "the device" : device.c_str(),
                compare::toleranceText(o.judgedBy()).c_str(), passed ? "PASSED" : "FAILED");
    return passed ? 0 : 1;
}

}  // namespace crystals
