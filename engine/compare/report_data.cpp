// results.json and junit.xml of a --report, and the text both and the page share.
#include <cmath>
#include <cstdio>

#include "compare/report.hpp"
#include "compare/report_text.hpp"

namespace crystals::compare {
namespace {

std::string number(double v, const char* format = "%.4f") {
    char text[64];
    std::snprintf(text, sizeof text, format, v);
    return text;
}

std::string jsonPath(const std::optional<std::filesystem::path>& p) {
    return p ? jsonString(p->string()) : "null";
}

std::string jsonOptional(const std::optional<std::string>& s) {
    return s ? jsonString(*s) : "null";
}

std::string verdictWord(Verdict v) {
    return v == Verdict::Match ? "match" : v == Verdict::Differs ? "differs" : "missing";
}

std::string jsonFigures(const CompareResult& r) {
    if (!r.comparable) return "\"psnr_db\": null, \"identical\": false, ";
    const bool identical = std::isinf(r.psnr);
    return "\"psnr_db\": " + (identical ? std::string("null") : number(r.psnr)) +
           ", \"identical\": " + (identical ? "true" : "false") +
           ", \"largest_difference\": " + std::to_string(int(r.maxDiff)) +
           ", \"differing_pixels\": " + std::to_string(r.differingPixels) +
           ", \"differing_percent\": " + number(100.0 * r.differingShare, "%.6f") + ", ";
}

std::string jsonRow(const ReportRow& row) {
    const Outcome& o = row.outcome;
    std::string fields;
    for (const FieldDifference& f : o.provenance)
        fields += std::string(fields.empty() ? "" : ", ") + "{\"key\": " + jsonString(f.key) +
                  ", \"expected\": " + jsonOptional(f.expected) +
                  ", \"actual\": " + jsonOptional(f.actual) + "}";
    const auto image = [&](bool has, const char* which) {
        return has ? jsonString(reportImage(o.pair.name, which)) : std::string("null");
    };
    return "    {\"name\": " + jsonString(o.pair.name) + ", \"verdict\": \"" +
           verdictWord(o.verdict) + "\", \"expected\": " + jsonPath(o.pair.expected) +
           ", \"actual\": " + jsonPath(o.pair.actual) + ", " + jsonFigures(o.result) +
           "\"reason\": " + (o.reason.empty() ? "null" : jsonString(o.reason)) +
           ", \"note\": " + (o.note.empty() ? "null" : jsonString(o.note)) +
           ", \"provenance_differences\": [" + fields +
           "], \"images\": {\"expected\": " + image(row.expectedImage, "expected") +
           ", \"actual\": " + image(row.actualImage, "actual") +
           ", \"difference\": " + image(row.diffImage, "diff") + "}}";
}

}  // namespace

std::string reportImage(const std::string& pairName, const char* which) {
    std::string stem = pairName;
    if (stem.size() > 4 && (stem.ends_with(".png") || stem.ends_with(".PNG")))
        stem.resize(stem.size() - 4);
    return "images/" + stem + "." + which + ".png";
}

std::string figuresText(const Outcome& o, const Tolerance& t) {
    if (o.verdict == Verdict::Missing || !o.result.comparable) return o.reason;
    const CompareResult& r = o.result;
    return "PSNR " + (std::isinf(r.psnr) ? std::string("inf") : number(r.psnr, "%.2f")) +
           " dB (min " + number(t.minPsnr, "%g") + "), largest difference " +
           std::to_string(int(r.maxDiff)) + ", " + std::to_string(r.differingPixels) + " pixels (" +
           number(100.0 * r.differingShare, "%.3f") + "%) over " +
           std::to_string(t.perPixelThreshold) + " (max " +
           number(100.0 * t.maxDifferingShare, "%g") + "%)" +
           (o.reason.empty() ? "" : "; " + o.reason);
}

std::string resultsJson(const std::vector<ReportRow>& rows, const ReportInfo& info) {
    const Counts c = countOf(rows);
    std::string pairs;
    for (const ReportRow& row : rows) pairs += (pairs.empty() ? "" : ",\n") + jsonRow(row);
    const Tolerance& t = info.tolerance;
    return "{\n  \"tool\": " + jsonString(info.software + " --compare") +
           ",\n  \"expected\": " + jsonString(info.expected) +
           ",\n  \"actual\": " + jsonString(info.actual) +
           ",\n  \"tolerance\": {\"min_psnr_db\": " + number(t.minPsnr, "%g") +
           ", \"max_differing_percent\": " + number(100.0 * t.maxDifferingShare, "%g") +
           ", \"pixel_threshold\": " + std::to_string(t.perPixelThreshold) +
           "},\n  \"summary\": {\"pairs\": " + std::to_string(rows.size()) +
           ", \"match\": " + std::to_string(c.match) +
           ", \"differs\": " + std::to_string(c.differs) +
           ", \"missing\": " + std::to_string(c.missing) +
           ", \"passed\": " + (c.match == rows.size() ? "true" : "false") + "},\n  \"pairs\": [\n" +
           pairs + "\n  ]\n}\n";
}

std::string junitXml(const std::vector<ReportRow>& rows, const ReportInfo& info) {
    const Counts c = countOf(rows);
    const std::string failures = std::to_string(c.differs + c.missing);
    const std::string tests = std::to_string(rows.size());
    std::string cases;
    for (const ReportRow& row : rows) {
        const Outcome& o = row.outcome;
        cases += "    <testcase classname=\"crystals.compare\" name=\"" + xmlText(o.pair.name) +
                 "\" time=\"0\"";
        if (o.verdict == Verdict::Match) {
            cases += "/>\n";
            continue;
        }
        std::string detail = figuresText(o, info.tolerance);
        if (!o.note.empty()) detail += "\n" + o.note;
        for (const FieldDifference& f : o.provenance)
            detail += "\n" + f.key + ": expected " + f.expected.value_or("(none)") + ", actual " +
                      f.actual.value_or("(none)");
        cases += ">\n      <failure message=\"" + xmlText(verdictName(o.verdict)) + ": " +
                 xmlText(figuresText(o, info.tolerance)) + "\" type=\"" + verdictWord(o.verdict) +
                 "\">" + xmlText(detail) + "</failure>\n    </testcase>\n";
    }
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"crystals --compare\" "
           "tests=\"" +
           tests + "\" failures=\"" + failures +
           "\">\n  <testsuite "
           "name=\"crystals.compare\" tests=\"" +
           tests + "\" failures=\"" + failures + "\" errors=\"0\" skipped=\"0\">\n" + cases +
           "  </testsuite>\n</testsuites>\n";
}

}  // namespace crystals::compare
