// The report's files as text: results.json and junit.xml hold every pair with its verdict and
// figures, failures first; names are escaped in HTML, XML, JSON and image paths.
#include <gtest/gtest.h>

#include "compare/report.hpp"
#include "compare/report_text.hpp"
#include "support/expect_contains.hpp"

namespace crystals::compare {
namespace {

ReportRow row(const std::string& name, Verdict v, double psnr = 50.0) {
    ReportRow r;
    r.outcome.pair = {name, "e/" + name, "a/" + name};
    r.outcome.verdict = v;
    r.outcome.result.comparable = v != Verdict::Missing;
    r.outcome.result.psnr = psnr;
    r.outcome.result.maxDiff = 12;
    r.outcome.result.differingPixels = 3;
    r.outcome.result.differingShare = 0.003;
    if (v == Verdict::Missing) r.outcome.reason = "only in EXPECTED";
    r.expectedImage = r.actualImage = r.diffImage = v != Verdict::Missing;
    return r;
}

const ReportInfo kInfo{"crystals 9", "goldens", "frames", kGoldenTolerance};

TEST(Report, ResultsJsonHoldsEveryPair) {
    const std::vector rows = {row("a.png", Verdict::Match), row("b.png", Verdict::Differs, 30.0),
                              row("c.png", Verdict::Missing)};
    const std::string json = resultsJson(rows, kInfo);
    EXPECT_CONTAINS(json, "\"pairs\": 3, \"match\": 1, \"differs\": 1, \"missing\": 1");
    EXPECT_CONTAINS(json, "\"passed\": false");
    EXPECT_CONTAINS(json, "\"name\": \"b.png\", \"verdict\": \"differs\"");
    EXPECT_CONTAINS(json, "\"psnr_db\": 30.0000");
    EXPECT_CONTAINS(json, "\"reason\": \"only in EXPECTED\"");
    EXPECT_CONTAINS(json, "\"difference\": \"images/a.diff.png\"");
    EXPECT_CONTAINS(json, "\"min_psnr_db\": 45");
}

TEST(Report, JunitCountsFailures) {
    const std::vector rows = {row("a.png", Verdict::Match), row("b.png", Verdict::Differs, 30.0)};
    const std::string xml = junitXml(rows, kInfo);
    EXPECT_CONTAINS(xml, "<testsuite name=\"crystals.compare\" tests=\"2\" failures=\"1\"");
    EXPECT_CONTAINS(xml, "<testcase classname=\"crystals.compare\" name=\"a.png\" time=\"0\"/>");
    EXPECT_CONTAINS(xml, "<failure message=\"DIFFERS: PSNR 30.00 dB");
}

TEST(Report, NamesAreEscaped) {
    EXPECT_EQ(jsonString("a\"b\\c\n"), "\"a\\\"b\\\\c\\u000a\"");
    EXPECT_EQ(xmlText("<a href='x'>&\"</a>"), "&lt;a href=&#39;x&#39;&gt;&amp;&quot;&lt;/a&gt;");
    EXPECT_EQ(urlPath("images/a b#?.png"), "images/a%20b%23%3F.png");
    const std::string html = reportHtml({row("<b>.png", Verdict::Differs)}, kInfo);
    EXPECT_CONTAINS(html, "&lt;b&gt;.png");
    EXPECT_CONTAINS(html, "src=\"images/%3Cb%3E.expected.png\"");
    EXPECT_EQ(html.find("<b>.png"), std::string::npos);
}

TEST(Report, PageHasItsScriptAndNoNetwork) {
    const std::string html = reportHtml({row("a.png", Verdict::Match)}, kInfo);
    EXPECT_CONTAINS(html, "data-state");
    EXPECT_EQ(html.find("http"), std::string::npos);  // nothing fetched: it works from file://
    EXPECT_EQ(reportImage("frame-0001.png", "actual"), "images/frame-0001.actual.png");
}

}  // namespace
}  // namespace crystals::compare
