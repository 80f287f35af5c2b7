// A private Xvfb managed by twm, for what only a window manager does: minimising (iconifying)
// a window on request. The tests' shared display has none, so an iconify there is a no-op.
#pragma once

#include <filesystem>
#include <string>

#include "core/non_copyable.hpp"
#include "test_display.hpp"

namespace crystals::test {

class ManagedDisplay : NonMovable {
  public:
    // Starts Xvfb and twm (configuration written into `dir`) and waits until twm manages the
    // screen. Throws std::runtime_error naming what failed.
    explicit ManagedDisplay(const std::filesystem::path& dir);
    ~ManagedDisplay();
    const std::string& name() const { return xvfb_.name; }

  private:
    PrivateXvfb xvfb_;
    pid_t twm_ = -1;
};

}  // namespace crystals::test
