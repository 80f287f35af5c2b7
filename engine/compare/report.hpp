// --report DIR (docs/compare.md#the-report): index.html, a static page that works from file://
// without a network, results.json and junit.xml, from the outcomes of one --compare; the
// images the page shows are written under DIR/images/ by the caller, as reportImage names them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "compare/image_compare.hpp"
#include "compare/pairs.hpp"

namespace crystals::compare {

// What a report shows of one pair: its outcome (without its pictures) and which images exist.
struct ReportRow {
    Outcome outcome;  // expected and actual reset: the pictures are files by then
    bool expectedImage = false, actualImage = false, diffImage = false;
};

// "images/NAME.expected.png" ("expected", "actual", "diff"), relative to the report folder.
std::string reportImage(const std::string& pairName, const char* which);

// "PSNR 39.80 dB (min 45), largest difference 3, 12 pixels (0.004%) over 8 (max 0.1%)", or the
// reason a pair differs.
std::string figuresText(const Outcome& outcome, const Tolerance& t);

struct ReportInfo {
    std::string software;          // "crystals 1.2.0"
    std::string expected, actual;  // the paths as given
    Tolerance tolerance;
};

// Writes DIR/index.html, DIR/results.json and DIR/junit.xml (each replaced whole, through the
// files layer). Rows that differ or are missing come first, each group by name. Throws
// crystals::Error naming the file.
void writeReport(const std::filesystem::path& dir, std::vector<ReportRow> rows,
                 const ReportInfo& info);

// The page alone, for writeReport and its tests.
std::string reportHtml(const std::vector<ReportRow>& rows, const ReportInfo& info);
std::string resultsJson(const std::vector<ReportRow>& rows, const ReportInfo& info);
std::string junitXml(const std::vector<ReportRow>& rows, const ReportInfo& info);

// Writes `bytes` to `path` through files::Output (a temporary renamed into place); throws
// crystals::Error "cannot write "PATH": CAUSE".
void writeFileBytes(const std::filesystem::path& path, std::span<const std::byte> bytes);

}  // namespace crystals::compare
