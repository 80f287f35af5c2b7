// The overlay's edits of the post chain (render/programs/chain_edit): which ones apply to a chain,
// and what a move or a removal does to the entries kept per effect.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "render/programs/builtin_effects.hpp"
#include "render/programs/chain_edit.hpp"

namespace crystals {
namespace {

using Kind = ChainEdit::Kind;
const std::vector<std::string> kChain = {"copy", "invert", "blur"};

std::vector<std::string> edited(const ChainEdit& edit) {
    std::vector<std::string> chain = kChain;
    EXPECT_EQ(chainEditRefusal(edit, chain.size()), "");
    applyChainEdit(chain, edit);
    return chain;
}

TEST(ChainEdit, MoveUpSwapsWithTheEntryBefore) {
    EXPECT_EQ(edited({Kind::MoveUp, 1, {}}), (std::vector<std::string>{"invert", "copy", "blur"}));
    EXPECT_EQ(edited({Kind::MoveUp, 2, {}}), (std::vector<std::string>{"copy", "blur", "invert"}));
}

TEST(ChainEdit, MoveDownSwapsWithTheEntryAfter) {
    EXPECT_EQ(edited({Kind::MoveDown, 0, {}}),
              (std::vector<std::string>{"invert", "copy", "blur"}));
    EXPECT_EQ(edited({Kind::MoveDown, 1, {}}),
              (std::vector<std::string>{"copy", "blur", "invert"}));
}

TEST(ChainEdit, RemoveErasesOnlyThatEntry) {
    EXPECT_EQ(edited({Kind::Remove, 1, {}}), (std::vector<std::string>{"copy", "blur"}));
    EXPECT_EQ(edited({Kind::Remove, 2, {}}), (std::vector<std::string>{"copy", "invert"}));
}

TEST(ChainEdit, AppendLeavesTheEntriesToTheCaller) {
    EXPECT_EQ(edited({Kind::Append, 0, "blur"}), kChain);
}

TEST(ChainEdit, RefusesMovesPastTheEnds) {
    EXPECT_EQ(chainEditRefusal({Kind::MoveUp, 0, {}}, 3), "effect 1 is already first");
    EXPECT_EQ(chainEditRefusal({Kind::MoveDown, 2, {}}, 3), "effect 3 is already last");
    EXPECT_EQ(chainEditRefusal({Kind::MoveDown, 0, {}}, 1), "effect 1 is already last");
}

TEST(ChainEdit, RefusesEntriesOutsideTheChain) {
    EXPECT_EQ(chainEditRefusal({Kind::Remove, 3, {}}, 3), "effect 4: the chain has 3 effect(s)");
    EXPECT_EQ(chainEditRefusal({Kind::MoveUp, 0, {}}, 0), "effect 1: the chain has 0 effect(s)");
}

TEST(ChainEdit, AppendsOnlyBuiltInsUpToTheLimit) {
    for (const char* name : builtinEffectNames())
        EXPECT_EQ(chainEditRefusal({Kind::Append, 0, name}, 0), "") << name;
    EXPECT_EQ(chainEditRefusal({Kind::Append, 0, "sepia"}, 0), "sepia is not a built-in effect");
    EXPECT_EQ(chainEditRefusal({Kind::Append, 0, "copy"}, kMaxChainEffects),
              "the chain already holds 16 effects");
    EXPECT_EQ(chainEditRefusal({Kind::Append, 0, "copy"}, kMaxChainEffects - 1), "");
}

TEST(ChainEdit, DescribesEachEditForTheLog) {
    EXPECT_EQ(describeChainEdit({Kind::MoveUp, 1, {}}, "invert"), "effect 2 (invert) moved up");
    EXPECT_EQ(describeChainEdit({Kind::MoveDown, 0, {}}, "copy"), "effect 1 (copy) moved down");
    EXPECT_EQ(describeChainEdit({Kind::Remove, 2, {}}, "blur"), "effect 3 (blur) removed");
    EXPECT_EQ(describeChainEdit({Kind::Append, 0, "blur"}, ""), "blur appended");
}

}  // namespace
}  // namespace crystals
