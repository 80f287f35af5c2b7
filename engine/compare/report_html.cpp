// The report's page (one static file: its style, script and text inline, the images beside it
// under images/) and the writing of the report's three files.
#include <algorithm>

#include "compare/report.hpp"
#include "compare/report_page.hpp"
#include "compare/report_text.hpp"
#include "core/error.hpp"
#include "files/descriptor_name.hpp"
#include "files/error.hpp"
#include "files/output.hpp"

namespace crystals::compare {
namespace {

std::string rowClass(Verdict v) {
    return v == Verdict::Match ? "match" : v == Verdict::Differs ? "differs" : "missing";
}

std::string image(const std::string& pairName, const char* which) {
    return "<img src=\"" + xmlText(urlPath(reportImage(pairName, which))) + "\" alt=\"" + which +
           "\">";
}

std::string figure(const std::string& caption, const std::string& content,
                   const std::string& cls = {}) {
    return "<figure" + (cls.empty() ? "" : " class=\"" + cls + "\"") + "><figcaption>" + caption +
           "</figcaption>" + content + "</figure>";
}

std::string fieldsTable(const Outcome& o) {
    if (o.provenance.empty()) return {};
    std::string rows;
    for (const FieldDifference& f : o.provenance)
        rows += "<tr><td>" + xmlText(f.key) + "</td><td>" + xmlText(f.expected.value_or("(none)")) +
                "</td><td>" + xmlText(f.actual.value_or("(none)")) + "</td></tr>";
    return "<p>What drew them differs:</p><table class=\"fields\"><tr><th>field</th>"
           "<th>expected</th><th>actual</th></tr>" +
           rows + "</table>";
}

// Flip: one image that a button turns from expected to actual and back. Slide: actual over
// expected, shown up to the slider's position.
std::string flipAndSlide(const std::string& name) {
    const std::string e = xmlText(urlPath(reportImage(name, "expected")));
    const std::string a = xmlText(urlPath(reportImage(name, "actual")));
    const std::string flip =
        "<button type=\"button\">flip</button> showing <span class=\"showing\">expected</span>"
        "<img src=\"" +
        e + "\" data-expected=\"" + e + "\" data-actual=\"" + a +
        "\" data-showing=\"expected\" alt=\"flip\">";
    const std::string slide =
        "<input type=\"range\" min=\"0\" max=\"100\" value=\"50\" aria-label=\"slide\"> "
        "left of the line: actual<div class=\"stack\"><img src=\"" +
        e + "\" alt=\"expected\"><div class=\"over\"><img src=\"" + a +
        "\" alt=\"actual\"></div>"
        "</div>";
    return figure("expected / actual", flip, "flip") + figure("slide", slide, "slide");
}

std::string rowHtml(const ReportRow& row, const Tolerance& t) {
    const Outcome& o = row.outcome;
    const std::string& name = o.pair.name;
    std::string views;
    if (row.expectedImage) views += figure("expected", image(name, "expected"));
    if (row.actualImage) views += figure("actual", image(name, "actual"));
    if (row.diffImage) views += figure("difference", image(name, "diff"));
    if (row.expectedImage && row.actualImage) views += flipAndSlide(name);
    return "<section class=\"pair " + rowClass(o.verdict) + "\" data-name=\"" + xmlText(name) +
           "\"><h2><span class=\"verdict\">" + verdictName(o.verdict) + "</span>" + xmlText(name) +
           "</h2><p class=\"figures\">" + xmlText(figuresText(o, t)) + "</p>" +
           (o.note.empty() ? "" : "<p class=\"note\">" + xmlText(o.note) + "</p>") +
           fieldsTable(o) + "<div class=\"views\">" + views + "</div></section>\n";
}

}  // namespace

std::string reportHtml(const std::vector<ReportRow>& rows, const ReportInfo& info) {
    const Counts c = countOf(rows);
    std::string body;
    for (const ReportRow& row : rows) body += rowHtml(row, info.tolerance);
    return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
           "<title>crystals --compare: " +
           std::to_string(c.differs + c.missing) + " of " + std::to_string(rows.size()) +
           " differ</title><style>" + kReportStyle +
           "</style></head><body><header><h1>crystals --compare</h1><p>expected: " +
           xmlText(info.expected) + "<br>actual: " + xmlText(info.actual) + "</p><p>" +
           std::to_string(rows.size()) + " pairs: " + std::to_string(c.match) + " match, " +
           std::to_string(c.differs) + " differ, " + std::to_string(c.missing) +
           " missing. Tolerance: " + xmlText(toleranceText(info.tolerance)) +
           ".</p><p>Heat maps: the expected picture in grey; blue to cyan a difference within "
           "the pixel threshold, yellow to red beyond it, magenta outside one picture.</p>"
           "<p id=\"script-error\"></p><p>" +
           xmlText(info.software) + "</p></header>\n" + body + "<script>" + kReportScript +
           "</script></body></html>\n";
}

void writeFileBytes(const std::filesystem::path& path, std::span<const std::byte> bytes) {
    try {
        files::Output out(path);
        out.write(bytes);
        out.commit();
    } catch (const files::Error& e) {
        throw Error("cannot write \"" + files::outputLabel(path.string()) + "\": " + e.cause());
    }
}

void writeReport(const std::filesystem::path& dir, std::vector<ReportRow> rows,
                 const ReportInfo& info) {
    std::stable_sort(rows.begin(), rows.end(), [](const ReportRow& a, const ReportRow& b) {
        return (a.outcome.verdict != Verdict::Match) > (b.outcome.verdict != Verdict::Match);
    });
    const auto write = [&](const char* name, const std::string& text) {
        writeFileBytes(dir / name, std::as_bytes(std::span(text.data(), text.size())));
    };
    write("results.json", resultsJson(rows, info));
    write("junit.xml", junitXml(rows, info));
    write("index.html", reportHtml(rows, info));
}

}  // namespace crystals::compare
