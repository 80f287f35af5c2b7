#include "cli/option_parser.hpp"

#include <string_view>
#include <vector>

namespace crystals {

void parseWithTable(std::span<const OptionSpec> table, std::span<const char* const> args,
                    Options& options) {
    std::vector<std::string_view> words;
    for (const char* arg : args) words.emplace_back(arg != nullptr ? arg : "");
    parseOptions(table, words, options);
}

}  // namespace crystals
