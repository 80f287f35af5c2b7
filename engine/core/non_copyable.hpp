// What a class's objects may not do, said once as a base instead of the deleted members each
// such class would repeat. NonCopyable: an owner that may move (vk::Unique, res::Archive: it
// declares its moves); NonMovable: neither, for objects whose address others hold or whose
// destructor undoes in place what the constructor did (a window, a signal watch, a device).
#pragma once

namespace crystals {

struct NonCopyable {
    NonCopyable() = default;
    NonCopyable(const NonCopyable&) = delete;
    NonCopyable& operator=(const NonCopyable&) = delete;
    NonCopyable(NonCopyable&&) = default;
    NonCopyable& operator=(NonCopyable&&) = default;

  protected:
    ~NonCopyable() = default;
};

// Not a NonCopyable: a class whose first member is one (vk::Unique) would grow by the two
// empty bases that cannot share an address.
struct NonMovable {
    NonMovable() = default;
    NonMovable(NonMovable&&) = delete;  // which deletes the copies too
    NonMovable& operator=(NonMovable&&) = delete;

  protected:
    ~NonMovable() = default;
};

}  // namespace crystals
