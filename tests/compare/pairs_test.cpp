// What --compare pairs and how it judges each pair, on real files: two folders by name, a side
// missing, a file against a folder, another size, bit depth or a file that is not a PNG, and
// the provenance fields that differ.
#include <gtest/gtest.h>

#include <fstream>

#include "compare/pairs.hpp"
#include "core/error.hpp"
#include "io/png.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace crystals::compare {
namespace {

class Pairs : public testing::Test {
  protected:
    fs::path png(const fs::path& path, uint32_t w, uint32_t h, uint8_t level,
                 std::vector<PngTextField> text = {}) {
        fs::create_directories(path.parent_path());
        std::vector<uint8_t> rgba(size_t{w} * h * 4, level);
        for (size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;
        writePng(path, w, h, rgba, false, text);
        return path;
    }
    fs::path text(const fs::path& path, const std::string& content) {
        fs::create_directories(path.parent_path());
        std::ofstream(path) << content;
        return path;
    }
    test::TempDir temp_;
    const fs::path dir_ = temp_.path();
};

TEST_F(Pairs, FoldersPairByNameWithMissingSides) {
    png(dir_ / "e" / "a.png", 4, 4, 10);
    png(dir_ / "e" / "b.png", 4, 4, 10);
    png(dir_ / "a" / "a.png", 4, 4, 10);
    png(dir_ / "a" / "c.png", 4, 4, 10);
    text(dir_ / "a" / "notes.txt", "not a picture");
    const auto pairs = pairsOf(dir_ / "e", dir_ / "a");
    ASSERT_EQ(pairs.size(), 3u);
    EXPECT_EQ(pairs[0].name, "a.png");
    EXPECT_TRUE(pairs[0].expected && pairs[0].actual);
    EXPECT_EQ(pairs[1].name, "b.png");
    EXPECT_FALSE(pairs[1].actual);
    EXPECT_EQ(pairs[2].name, "c.png");
    EXPECT_FALSE(pairs[2].expected);
    EXPECT_EQ(comparePair(pairs[0], kGoldenTolerance).verdict, Verdict::Match);
    const Outcome b = comparePair(pairs[1], kGoldenTolerance);
    EXPECT_EQ(b.verdict, Verdict::Missing);
    EXPECT_EQ(b.reason, "only in EXPECTED");
    EXPECT_EQ(comparePair(pairs[2], kGoldenTolerance).reason, "only in ACTUAL");
}

TEST_F(Pairs, AFolderThatDoesNotExistHasEveryFileMissing) {
    png(dir_ / "e" / "a.png", 4, 4, 10);
    const auto pairs = pairsOf(dir_ / "e", dir_ / "none");
    ASSERT_EQ(pairs.size(), 1u);
    EXPECT_EQ(comparePair(pairs[0], kGoldenTolerance).verdict, Verdict::Missing);
}

TEST_F(Pairs, UncomparablePathsAreErrors) {
    const fs::path file = png(dir_ / "a.png", 4, 4, 10);
    fs::create_directories(dir_ / "folder");
    EXPECT_THROW(pairsOf(dir_ / "x", dir_ / "y"), Error);
    try {
        pairsOf(file, dir_ / "folder");
        FAIL() << "a file against a folder";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("is a folder"), std::string::npos) << e.what();
    }
}

TEST_F(Pairs, AnotherSizeOrNotAPngIsADifferenceWithItsReason) {
    const Pair sized{"a.png", png(dir_ / "e.png", 8, 4, 10), png(dir_ / "a.png", 4, 4, 10)};
    const Outcome o = comparePair(sized, kGoldenTolerance);
    EXPECT_EQ(o.verdict, Verdict::Differs);
    EXPECT_EQ(o.reason, "size 4x4, expected 8x4");
    const Pair junk{"j.png", png(dir_ / "e2.png", 4, 4, 10), text(dir_ / "j.png", "hello")};
    const Outcome j = comparePair(junk, kGoldenTolerance);
    EXPECT_EQ(j.verdict, Verdict::Differs);
    EXPECT_NE(j.reason.find("not a valid PNG"), std::string::npos) << j.reason;
    EXPECT_NE(j.reason.find("j.png"), std::string::npos) << j.reason;
}

TEST_F(Pairs, ProvenanceDifferencesOnlyWhenPixelsDiffer) {
    const std::vector<PngTextField> mine = {{"Software", "crystals 1"}, {"crystals.msaa", "1"}};
    const std::vector<PngTextField> theirs = {
        {"Software", "crystals 1"}, {"crystals.msaa", "4"}, {"crystals.extra", "x"}};
    const Pair same{"s.png", png(dir_ / "s1.png", 4, 4, 10, mine),
                    png(dir_ / "s2.png", 4, 4, 10, theirs)};
    EXPECT_TRUE(comparePair(same, kGoldenTolerance).provenance.empty());
    const Pair other{"o.png", png(dir_ / "o1.png", 4, 4, 10, mine),
                     png(dir_ / "o2.png", 4, 4, 90, theirs)};
    const Outcome o = comparePair(other, kGoldenTolerance);
    EXPECT_EQ(o.verdict, Verdict::Differs);
    ASSERT_EQ(o.provenance.size(), 2u);
    EXPECT_EQ(o.provenance[0].key, "crystals.msaa");
    EXPECT_EQ(o.provenance[0].expected, "1");
    EXPECT_EQ(o.provenance[0].actual, "4");
    EXPECT_EQ(o.provenance[1].key, "crystals.extra");
    EXPECT_FALSE(o.provenance[1].expected);
    EXPECT_EQ(o.expected->text, mine);
}

}  // namespace
}  // namespace crystals::compare
