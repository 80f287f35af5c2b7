// An edit of the post chain asked for on the overlay: an entry moved one place up or down,
// removed, or a built-in effect appended. Pure logic: the post chain applies it to its entries
// (each entry's pipeline, label and reload key together).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace crystals {

// The most effects the overlay lets the chain hold (each holds a descriptor set).
inline constexpr size_t kMaxChainEffects = 16;

struct ChainEdit {
    enum class Kind { MoveUp, MoveDown, Remove, Append };
    Kind kind = Kind::MoveUp;
    size_t index = 0;     // the entry moved or removed
    std::string builtin;  // Append: the built-in effect's name
    bool operator==(const ChainEdit&) const = default;
};

// Why `edit` cannot apply to a chain of `size` entries ("effect 1 is already the first"); empty
// when it can.
std::string chainEditRefusal(const ChainEdit& edit, size_t size);

// Moves or erases `entries[edit.index]` as a MoveUp, MoveDown or Remove edit that
// chainEditRefusal accepts; an Append is the caller's (it has the new entry).
template <class T>
void applyChainEdit(std::vector<T>& entries, const ChainEdit& edit) {
    const size_t i = edit.index;
    switch (edit.kind) {
        case ChainEdit::Kind::MoveUp:
            std::swap(entries[i - 1], entries[i]);
            break;
        case ChainEdit::Kind::MoveDown:
            std::swap(entries[i], entries[i + 1]);
            break;
        case ChainEdit::Kind::Remove:
            entries.erase(entries.begin() + static_cast<std::ptrdiff_t>(i));
            break;
        case ChainEdit::Kind::Append:
            break;
    }
}

// "effect 2 (invert) moved up", "blur appended" for the log.
std::string describeChainEdit(const ChainEdit& edit, const std::string& label);

}  // namespace crystals
