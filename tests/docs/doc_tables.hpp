// What the documentation test changes, provides and expects, in plain tables (doc_tables.cpp)
// so that every difference between a document's command and what the test runs is visible in
// one place and printed when it applies. See tests/docs/README.md.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace crystals::docs {

// Replaces every `from` in the commands of `document` by `to` (a smaller size, fewer frames, a
// window that closes): the example stays as a reader would type it. Each one must be used.
struct Substitution {
    std::string_view document, from, to, why;
};

// A file the examples of `document` name and assume, written into each example's folder first.
struct Fixture {
    enum class Source {
        text,           // `content` itself
        documentBlock,  // the document's first fenced block of language `content`
        sourceFolder,   // a copy of the repository's folder `content`
    };
    std::string_view document, path;
    Source source;
    std::string_view content;
};

// A program never run by this test, whatever document shows it, and why.
struct NeverRun {
    std::string_view program;  // a command's first word, or the last part of its path
    std::string_view reason;
};

// How many commands each document runs and skips: a block refenced as text or marked as not
// run changes these, so an example cannot stop running unnoticed.
struct ExpectedCount {
    std::string_view document;
    int run, skipped;
};

// A command that fails today because of a bug being fixed elsewhere: its failure is reported,
// not counted, and the test fails once it runs, so that the entry is removed.
struct KnownFailure {
    std::string_view document, commandStart, why;
};

std::span<const Substitution> substitutions();
std::span<const Fixture> fixtures();
std::span<const NeverRun> neverRun();
std::span<const ExpectedCount> expectedCounts();
std::span<const KnownFailure> knownFailures();

// `text` with every substitution of `document` applied, in the table's order (the docs test,
// and tests/farm on the blocks it runs): `used` (one flag per entry of substitutions()) marks
// those that matched, `applied` gets the why of each replacement made.
std::string substitute(std::string_view document, std::string_view text, std::vector<bool>& used,
                       std::vector<std::string>& applied);

}  // namespace crystals::docs
