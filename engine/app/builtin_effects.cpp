#include "app/builtin_effects.hpp"

#include <array>

namespace crystals {
namespace {

constexpr std::array<const char*, 3> kEffectNames{"copy", "invert", "blur"};

}  // namespace

std::span<const char* const> builtinEffectNames() {
    return kEffectNames;
}

}  // namespace crystals
