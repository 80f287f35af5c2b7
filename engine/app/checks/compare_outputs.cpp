#include "app/checks/compare_outputs.hpp"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "app/shared/provenance.hpp"
#include "cli/options.hpp"
#include "compare/heat_map.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "io/png.hpp"

namespace fs = std::filesystem;

namespace crystals {
namespace {

using compare::Outcome;
using compare::Verdict;

void makeFolder(const fs::path& dir, const char* option) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        throw Error(std::string(option) + " \"" + dir.string() + "\": cannot create the folder" +
                    (ec ? ": " + ec.message() : ""));
}

// The pair's line, what the caller adds (a stage) and the fields of what drew them that differ.
void print(const Outcome& o, const compare::Tolerance& t) {
    std::printf("%-8s %s: %s\n", compare::verdictName(o.verdict), o.pair.name.c_str(),
                compare::figuresText(o, t).c_str());
    if (!o.note.empty()) std::printf("         %s\n", o.note.c_str());
    for (const compare::FieldDifference& f : o.provenance)
        std::printf("         %s: expected \"%s\", actual \"%s\"\n", f.key.c_str(),
                    f.expected.value_or("(none)").c_str(), f.actual.value_or("(none)").c_str());
    std::fflush(stdout);
}

void writeHeatMap(const fs::path& path, const Outcome& o, int threshold) {
    const compare::Image heat = heatMap(o.actual->image, o.expected->image, threshold);
    const std::vector<PngTextField> text = {
        {"Software", softwareName()},
        {"crystals.image",
         "heat map of a difference, pixel threshold " + std::to_string(threshold)},
    };
    writePng(path, heat.width, heat.height, heat.rgba, false, text);
}

bool drawable(const std::optional<compare::PngFile>& f) {
    return f && f->image.width > 0 && f->image.height > 0;
}

// The report's copies of the two files (their bytes as they are) and its heat map.
compare::ReportRow addToReport(const fs::path& dir, Outcome o, int threshold) {
    compare::ReportRow row;
    const std::string& name = o.pair.name;
    if (drawable(o.expected)) {
        compare::writeFileBytes(dir / compare::reportImage(name, "expected"), o.expected->bytes);
        row.expectedImage = true;
    }
    if (drawable(o.actual)) {
        compare::writeFileBytes(dir / compare::reportImage(name, "actual"), o.actual->bytes);
        row.actualImage = true;
    }
    if (row.expectedImage && row.actualImage) {
        writeHeatMap(dir / compare::reportImage(name, "diff"), o, threshold);
        row.diffImage = true;
    }
    o.expected.reset();
    o.actual.reset();
    row.outcome = std::move(o);
    return row;
}

}  // namespace

CompareOutputs::CompareOutputs(const Options& o, std::string expectedLabel, std::string actualLabel)
    : o_(&o), expected_(std::move(expectedLabel)), actual_(std::move(actualLabel)) {
    if (o.diffDir) makeFolder(*o.diffDir, "--diff");
    if (o.reportDir) makeFolder(fs::path(*o.reportDir) / "images", "--report");
}

void CompareOutputs::add(Outcome outcome) {
    const int threshold = o_->judgedBy().perPixelThreshold;
    print(outcome, o_->judgedBy());
    ++count_;
    if (outcome.verdict != Verdict::Match) ++failed_;
    if (o_->diffDir && outcome.verdict == Verdict::Differs && drawable(outcome.expected) &&
        drawable(outcome.actual)) {
        const fs::path name = fs::path(compare::reportImage(outcome.pair.name, "diff")).filename();
        writeHeatMap(fs::path(*o_->diffDir) / name, outcome, threshold);
    }
    if (o_->reportDir) rows_.push_back(addToReport(*o_->reportDir, std::move(outcome), threshold));
}

void CompareOutputs::finish(const Log& log) {
    if (!o_->reportDir) return;
    compare::writeReport(*o_->reportDir, std::move(rows_),
                         {softwareName(), expected_, actual_, o_->judgedBy()});
    rows_.clear();
    log.normal("wrote the report " + (fs::path(*o_->reportDir) / "index.html").string());
}

}  // namespace crystals
