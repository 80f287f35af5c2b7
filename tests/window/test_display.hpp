// X displays for the window tests: a private Xvfb on a free display number, and the display
// the tests use ($DISPLAY, or a private Xvfb when it is unset).
#pragma once

#include <sys/types.h>

#include <string>

#include "core/non_copyable.hpp"

namespace crystals::test {

struct PrivateXvfb {
    std::string name;  // ":N"
    pid_t pid;
};
// Xvfb on a free display number, 1920x1080x24; throws std::runtime_error when none is free.
PrivateXvfb startXvfb();

// A display for the tests: $DISPLAY when set, else a private Xvfb started on a free number
// (stopped by the destructor).
class TestDisplay : NonMovable {
  public:
    TestDisplay();
    ~TestDisplay();
    const std::string& name() const { return name_; }

  private:
    std::string name_;
    pid_t xvfb_ = -1;
};

}  // namespace crystals::test
