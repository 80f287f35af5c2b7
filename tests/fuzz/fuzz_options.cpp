// Fuzz target: the command line (crystals::parseOptions). The input is split at NUL bytes into
// arguments; a bad command line must end in UsageError (exit 2), nothing else.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "cli/options.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::vector<std::string> words(1);
    for (size_t i = 0; i < size; ++i) {
        if (data[i] == 0)
            words.emplace_back();
        else
            words.back() += static_cast<char>(data[i]);
    }
    std::vector<const char*> args;
    for (const std::string& w : words) args.push_back(w.c_str());
    try {
        (void)crystals::parseOptions(std::span<const char* const>(args));
    } catch (const crystals::UsageError&) {
    }
    return 0;
}
