#include "render/programs/chain_edit.hpp"

#include <algorithm>

#include "render/programs/builtin_effects.hpp"

namespace crystals {

std::string chainEditRefusal(const ChainEdit& edit, size_t size) {
    const std::string entry = "effect " + std::to_string(edit.index + 1);
    if (edit.kind == ChainEdit::Kind::Append) {
        const auto names = builtinEffectNames();
        if (std::find(names.begin(), names.end(), edit.builtin) == names.end())
            return edit.builtin + " is not a built-in effect";
        if (size >= kMaxChainEffects)
            return "the chain already holds " + std::to_string(kMaxChainEffects) + " effects";
        return {};
    }
    if (edit.index >= size) return entry + ": the chain has " + std::to_string(size) + " effect(s)";
    if (edit.kind == ChainEdit::Kind::MoveUp && edit.index == 0) return entry + " is already first";
    if (edit.kind == ChainEdit::Kind::MoveDown && edit.index + 1 == size)
        return entry + " is already last";
    return {};
}

std::string describeChainEdit(const ChainEdit& edit, const std::string& label) {
    const std::string entry = "effect " + std::to_string(edit.index + 1) + " (" + label + ")";
    switch (edit.kind) {
        case ChainEdit::Kind::MoveUp:
            return entry + " moved up";
        case ChainEdit::Kind::MoveDown:
            return entry + " moved down";
        case ChainEdit::Kind::Remove:
            return entry + " removed";
        case ChainEdit::Kind::Append:
            break;
    }
    return edit.builtin + " appended";
}

}  // namespace crystals
