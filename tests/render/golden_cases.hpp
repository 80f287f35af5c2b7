// The golden-image cases of golden_cases.txt, shared by the render tests.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace crystals::test {

struct GoldenCase {
    std::string name;
    std::vector<std::string> args;
};
// How GoogleTest prints a case (in test listings, and so in ctest's names): its name.
inline void PrintTo(const GoldenCase& c, std::ostream* out) {
    *out << c.name;
}

std::vector<GoldenCase> loadGoldenCases(const std::string& path);

}  // namespace crystals::test
