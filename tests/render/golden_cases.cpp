#include "golden_cases.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace crystals::test {

std::vector<GoldenCase> loadGoldenCases(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open the golden cases");
    std::vector<GoldenCase> cases;
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (line.empty() || line[0] == '#') continue;
        auto colon = line.find(':');
        if (colon == std::string::npos || colon == 0)
            throw std::runtime_error(path + ":" + std::to_string(number) + ": expected NAME: ARGS");
        GoldenCase c{line.substr(0, colon), {}};
        std::istringstream words(line.substr(colon + 1));
        for (std::string w; words >> w;) c.args.push_back(w);
        cases.push_back(std::move(c));
    }
    return cases;
}

}  // namespace crystals::test
