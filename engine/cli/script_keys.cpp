#include "cli/script_keys.hpp"

#include <array>

namespace crystals {
namespace {

constexpr std::array<const char*, 46> kScriptKeyNames{
    "A",      "B",   "C",   "D",  "E",    "F",    "G",     "H",     "I",     "J",  "K", "L",
    "M",      "N",   "O",   "P",  "Q",    "R",    "S",     "T",     "U",     "V",  "W", "X",
    "Y",      "Z",   "0",   "1",  "2",    "3",    "4",     "5",     "6",     "7",  "8", "9",
    "Escape", "F11", "F12", "Up", "Down", "Left", "Right", "Space", "Enter", "Tab"};

}  // namespace

std::span<const char* const> scriptKeyNames() {
    return kScriptKeyNames;
}

}  // namespace crystals
