// The two bases of core/non_copyable.hpp: what a class that inherits one may still do, and that
// an empty base costs it no room.
#include <gtest/gtest.h>

#include <memory>
#include <type_traits>
#include <utility>

#include "core/non_copyable.hpp"

namespace crystals {
namespace {

struct Owner : NonCopyable {
    std::unique_ptr<int> value;
};

struct Pinned : NonMovable {
    int value = 0;
};

// A class with a destructor of its own and no moves declared: C++ declares it none.
struct PinnedOwner : NonCopyable {
    ~PinnedOwner() {}
};

static_assert(!std::is_copy_constructible_v<Owner> && !std::is_copy_assignable_v<Owner>);
static_assert(std::is_nothrow_move_constructible_v<Owner> &&
              std::is_nothrow_move_assignable_v<Owner>);
static_assert(!std::is_copy_constructible_v<Pinned> && !std::is_copy_assignable_v<Pinned>);
static_assert(!std::is_move_constructible_v<Pinned> && !std::is_move_assignable_v<Pinned>);
static_assert(!std::is_move_constructible_v<PinnedOwner> &&
              !std::is_copy_constructible_v<PinnedOwner>);
static_assert(sizeof(Owner) == sizeof(std::unique_ptr<int>) && sizeof(Pinned) == sizeof(int));

TEST(NonCopyable, AMoveTakesWhatTheOwnerHeld) {
    Owner a;
    a.value = std::make_unique<int>(7);
    Owner b = std::move(a);
    ASSERT_NE(b.value, nullptr);
    EXPECT_EQ(*b.value, 7);
    EXPECT_EQ(a.value, nullptr);  // NOLINT: moved from, on purpose
    Owner c;
    c = std::move(b);
    EXPECT_EQ(*c.value, 7);
}

}  // namespace
}  // namespace crystals
