// --benchmark: one JSON object on standard output, and its default frame count.
#include "cli_fixture.hpp"

namespace {

using namespace cli_tests;

// A flat JSON object's members, each value as written (strings unquoted, without escapes);
// empty when `text` is not one object of string, number, true, false or null members.
std::map<std::string, std::string> flatJson(const std::string& text) {
    std::map<std::string, std::string> members;
    size_t i = 0;
    const auto skip = [&] {
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    };
    const auto string = [&](std::string& out) {
        if (i >= text.size() || text[i] != '"') return false;
        const size_t end = text.find('"', i + 1);
        if (end == std::string::npos) return false;
        out = text.substr(i + 1, end - i - 1);
        i = end + 1;
        return true;
    };
    skip();
    if (i >= text.size() || text[i++] != '{') return {};
    for (;;) {
        skip();
        std::string key, value;
        if (!string(key)) return {};
        skip();
        if (i >= text.size() || text[i++] != ':') return {};
        skip();
        if (!string(value)) {
            const size_t end = text.find_first_of(",}", i);
            if (end == std::string::npos) return {};
            value = text.substr(i, end - i);
            while (!value.empty() && std::isspace(static_cast<unsigned char>(value.back())))
                value.pop_back();
            const bool word = value == "true" || value == "false" || value == "null";
            char* stop = nullptr;
            std::strtod(value.c_str(), &stop);
            if (!word && (value.empty() || *stop != '\0')) return {};
            i = end;
        }
        if (!members.emplace(key, value).second) return {};
        skip();
        if (i < text.size() && text[i] == ',') {
            ++i;
            continue;
        }
        if (i >= text.size() || text[i++] != '}') return {};
        skip();
        return i == text.size() ? members : std::map<std::string, std::string>{};
    }
}
TEST_F(Cli, BenchmarkPrintsOneJsonObject) {
    const auto r = crystals::test::capture(
        {CRYSTALS_BIN, "--benchmark", "--gpu", "llvmpipe", "--frames", "5", "--size", "64x36",
         "--effects", "blur", "--msaa", "2", "--overlay", "--turn", "4:-2", "-l", "3"},
        {.cwd = work()});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto json = flatJson(r.out);
    ASSERT_FALSE(json.empty()) << "not one flat JSON object: " << r.out;
    EXPECT_EQ(json.at("frames"), "5");
    for (const char* key : {"mean_ms", "median_ms", "p95_ms", "p99_ms", "fps"})
        EXPECT_GT(std::strtod(json.at(key).c_str(), nullptr), 0.0) << key << " in " << r.out;
    EXPECT_GT(std::strtod(json.at("first_frame_ms").c_str(), nullptr), 0.0) << r.out;
    EXPECT_EQ(json.at("width"), "64");
    EXPECT_EQ(json.at("height"), "36");
    EXPECT_EQ(json.at("effects"), "blur");
    EXPECT_EQ(json.at("msaa"), "4");  // lavapipe offers 1 and 4: 2 rounds up
    EXPECT_EQ(json.at("msaa_requested"), "2");
    EXPECT_EQ(json.at("overlay"), "true");
    EXPECT_EQ(json.at("turn"), "4:-2");
    EXPECT_EQ(json.at("present"), "null");  // off screen
    EXPECT_NE(json.at("device").find("llvmpipe"), std::string::npos) << r.out;
    const auto version = crystals::test::capture({CRYSTALS_BIN, "--version"}, {.cwd = work()});
    EXPECT_EQ(version.out, "crystals " + json.at("version") + "\n");
}

// Without --frames, enough frames for the percentiles to mean something: never one frame and
// a zero mean.
TEST_F(Cli, BenchmarkDefaultsToManyFrames) {
    const auto r = crystals::test::capture(
        {CRYSTALS_BIN, "--benchmark", "--gpu", "llvmpipe", "--size", "16x16", "-l", "3"},
        {.cwd = work()});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto json = flatJson(r.out);
    ASSERT_FALSE(json.empty()) << r.out;
    EXPECT_EQ(json.at("frames"), "300");
    EXPECT_GT(std::strtod(json.at("mean_ms").c_str(), nullptr), 0.0) << r.out;
}

}  // namespace
