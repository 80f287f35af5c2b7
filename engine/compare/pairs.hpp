// What `crystals --compare EXPECTED ACTUAL` compares, and each pair's outcome: two files are
// one pair; two folders pair their PNG files by name (the files directly in each, sorted), a
// file on one side only being a pair with a side missing.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "compare/image_compare.hpp"
#include "compare/png_file.hpp"

namespace crystals::compare {

struct Pair {
    std::string name;  // the file name (ACTUAL's for two files)
    std::optional<std::filesystem::path> expected, actual;
};

// Throws crystals::Error naming the path: neither exists, a file against a folder, a folder
// that cannot be listed. A path that does not exist is a side with nothing on it.
std::vector<Pair> pairsOf(const std::filesystem::path& expected,
                          const std::filesystem::path& actual);

enum class Verdict { Match, Differs, Missing };

// A field of what drew the pictures (io/png_text.hpp) with another value on each side; an
// empty optional: the field is not in that file.
struct FieldDifference {
    std::string key;
    std::optional<std::string> expected, actual;
};

struct Outcome {
    Pair pair;
    Verdict verdict = Verdict::Differs;
    CompareResult result;  // measured when both load and have one size
    std::string reason;    // why it differs when not by the figures: a size, a load error
    std::string note;      // what the caller adds (--self-check: the stage that first differs)
    // When the pixels differ and both files record what drew them (io/png_text.hpp).
    std::vector<FieldDifference> provenance;
    std::optional<PngFile> expected, actual;  // what loaded
};

Outcome comparePair(const Pair& pair, const Tolerance& t);

// "match", "DIFFERS", "MISSING".
const char* verdictName(Verdict v);

}  // namespace crystals::compare
