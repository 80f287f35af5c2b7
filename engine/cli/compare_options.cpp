#include "cli/compare_options.hpp"

#include <cmath>

#include "cli/options.hpp"
#include "cli/text_values.hpp"
#include "cli/usage_error.hpp"

namespace crystals {

// The option takes two values: the parser calls this once for each, in order.
void parseCompare(Options& o, std::string_view value, const std::string& name) {
    if (value.empty()) failExpected(name, "a PNG file or a folder of them", value);
    if (!o.compare) {
        o.compare = ComparePaths{std::string(value), {}};
    } else if (o.compare->actual.empty()) {
        o.compare->actual = std::string(value);
    } else {
        throw UsageError(name + ": given twice (it compares one EXPECTED with one ACTUAL)");
    }
}

void parseDiffDir(Options& o, std::string_view value, const std::string& name) {
    if (value.empty()) failExpected(name, "a folder for the heat maps", value);
    o.diffDir = std::string(value);
}

void parseReportDir(Options& o, std::string_view value, const std::string& name) {
    if (value.empty()) failExpected(name, "a folder for the report", value);
    o.reportDir = std::string(value);
}

namespace {

// The tolerance with the options given so far over the defaults.
compare::Tolerance& given(Options& o) {
    return o.tolerance ? *o.tolerance : o.tolerance.emplace();
}

}  // namespace

void parseMinPsnr(Options& o, std::string_view value, const std::string& name) {
    const auto db = toFloat(value);
    if (!db || *db < 0.0f) failExpected(name, "a PSNR in dB >= 0, such as 45", value);
    given(o).minPsnr = *db;
}

void parseMaxDiffering(Options& o, std::string_view value, const std::string& name) {
    const auto percent = toFloat(value);
    if (!percent || *percent < 0.0f || *percent > 100.0f)
        failExpected(name, "a percentage 0..100, such as 0.1", value);
    given(o).maxDifferingShare = *percent / 100.0;
}

void parseReferences(Options& o, std::string_view value, const std::string& name) {
    if (value.empty()) failExpected(name, "a folder laid out like tests/render", value);
    o.referencesDir = std::string(value);
}

void parsePixelThreshold(Options& o, std::string_view value, const std::string& name) {
    const auto levels = toUnsigned(value, 0, 255);
    if (!levels) failExpected(name, "an integer 0..255", value);
    given(o).perPixelThreshold = static_cast<int>(*levels);
}

void checkCompareRules(const Options& o) {
    if (o.compare) {
        const char* other = o.headless       ? "--headless"
                            : o.benchmark    ? "--benchmark"
                            : o.listGpus     ? "--list-gpus"
                            : o.out          ? "--out"
                            : o.exportAssets ? "--export-assets"
                            : o.selfCheck    ? "--self-check"
                                             : nullptr;
        if (other)
            throw UsageError(std::string("--compare compares two PNGs or folders and exits; it "
                                         "does not combine with ") +
                             other);
    }
    if (o.selfCheck) {
        const char* other = o.headless    ? "--headless"
                            : o.benchmark ? "--benchmark"
                            : o.listGpus  ? "--list-gpus"
                            : o.out       ? "--out"
                            : !o.chain.empty() || !o.events.empty()
                                ? "--effects, --effect or --events"
                                : nullptr;
        if (other)
            throw UsageError(std::string("--self-check draws its own cases; it does not combine "
                                         "with ") +
                             other);
    }
    if (!o.selfCheck && (o.listStages || o.referencesDir))
        throw UsageError(std::string(o.listStages ? "--list-stages" : "--references") +
                         ": for --self-check (see --help)");
    if (o.compare || o.selfCheck) return;
    const char* needs = o.diffDir     ? "--diff"
                        : o.reportDir ? "--report"
                        : o.tolerance ? "--min-psnr, --max-differing, --pixel-threshold"
                                      : nullptr;
    if (needs)
        throw UsageError(std::string(needs) +
                         ": for --compare EXPECTED ACTUAL or --self-check (see --help)");
}

}  // namespace crystals
