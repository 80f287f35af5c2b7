#include "app/compare_command.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "app/provenance.hpp"
#include "cli/options.hpp"
#include "compare/heat_map.hpp"
#include "compare/report.hpp"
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

// The pair's line and the fields of what drew them that differ.
void print(const Outcome& o, const compare::Tolerance& t) {
    std::printf("%-8s %s: %s\n", compare::verdictName(o.verdict), o.pair.name.c_str(),
                compare::figuresText(o, t).c_str());
    for (const compare::FieldDifference& f : o.provenance)
        std::printf("         %s: expected \"%s\", actual \"%s\"\n", f.key.c_str(),
                    f.expected.value_or("(none)").c_str(), f.actual.value_or("(none)").c_str());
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

int runCompare(const Options& o, const Log& log) {
    const compare::Tolerance& t = o.tolerance;
    std::vector<compare::Pair> pairs;
    try {
        pairs = compare::pairsOf(o.compare->expected, o.compare->actual);
    } catch (const Error& e) {
        throw UsageError(std::string("--compare: ") + e.what());
    }
    if (o.diffDir) makeFolder(*o.diffDir, "--diff");
    if (o.reportDir) makeFolder(fs::path(*o.reportDir) / "images", "--report");
    std::vector<compare::ReportRow> rows;
    size_t failed = 0;
    for (const compare::Pair& pair : pairs) {
        Outcome outcome = compare::comparePair(pair, t);
        print(outcome, t);
        if (outcome.verdict != Verdict::Match) ++failed;
        if (o.diffDir && outcome.verdict == Verdict::Differs && drawable(outcome.expected) &&
            drawable(outcome.actual)) {
            const fs::path path = fs::path(*o.diffDir) / compare::reportImage(pair.name, "diff");
            writeHeatMap(fs::path(*o.diffDir) / path.filename(), outcome, t.perPixelThreshold);
        }
        if (o.reportDir)
            rows.push_back(addToReport(*o.reportDir, std::move(outcome), t.perPixelThreshold));
    }
    if (o.reportDir) {
        compare::writeReport(*o.reportDir, std::move(rows),
                             {softwareName(), o.compare->expected, o.compare->actual, t});
        log.normal("wrote the report " + (fs::path(*o.reportDir) / "index.html").string());
    }
    std::printf("%zu of %zu differ or are missing (tolerance: %s)\n", failed, pairs.size(),
                compare::toleranceText(t).c_str());
    std::fflush(stdout);
    return failed == 0 ? 0 : 1;
}

}  // namespace crystals
