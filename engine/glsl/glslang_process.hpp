// glslang for the length of one compile: the process is initialised on first use (and finalised
// at exit), and compiles are serialised.
#pragma once

#include <mutex>

namespace glsl::detail {

class GlslangLock {
  public:
    GlslangLock();

  private:
    std::lock_guard<std::mutex> lock_;
};

}  // namespace glsl::detail
