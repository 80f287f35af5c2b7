// One GL-dialect compile on a thread of its own, so that a slow compile never holds a frame.
// glslang cannot be cancelled: a job abandoned (dropped) keeps its thread until the compile
// ends, then its result is thrown away. The job owns everything the thread touches.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "glsl/program.hpp"

namespace crystals {

class BackgroundCompile {
  public:
    struct Result {
        std::optional<glsl::Program> program;  // empty when it failed
        std::string error;                     // "path:line: message" lines when it failed
        double compileMs = 0.0;
    };

    // Starts compiling at once. `checkGlOnly` applies glsl::checkGlOnlyFeatures to the fragment
    // stage first (the effects' rule).
    BackgroundCompile(glsl::Source vertex, glsl::Source fragment, bool checkGlOnly);
    BackgroundCompile(const BackgroundCompile&) = delete;
    BackgroundCompile& operator=(const BackgroundCompile&) = delete;
    ~BackgroundCompile();  // never waits: a running compile is left to end on its own

    // The result once the compile ended; nullopt while it runs. Taken once.
    std::optional<Result> take();
    double secondsRunning() const;

    // Waits up to `seconds` for every job still running (abandoned ones included); false when
    // some were still running then.
    static bool waitForAll(double seconds);

  private:
    struct Shared;
    std::shared_ptr<Shared> shared_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace crystals
