#include "render/programs/background_compile.hpp"

#include <condition_variable>
#include <mutex>
#include <thread>

#include "glsl/gl_dialect.hpp"

namespace crystals {
namespace {

using Clock = std::chrono::steady_clock;

// The jobs whose threads still run, for waitForAll.
std::mutex runningMutex;
std::condition_variable runningChanged;
int runningCount = 0;

}  // namespace

struct BackgroundCompile::Shared {
    std::mutex mutex;
    bool done = false;
    Result result;
};

BackgroundCompile::BackgroundCompile(glsl::Source vertex, glsl::Source fragment, bool checkGlOnly)
    : shared_(std::make_shared<Shared>()), start_(Clock::now()) {
    {
        std::lock_guard lock(runningMutex);
        ++runningCount;
    }
    std::thread([shared = shared_, vertex = std::move(vertex), fragment = std::move(fragment),
                 checkGlOnly, start = start_] {
        Result result;
        try {
            if (checkGlOnly) glsl::checkGlOnlyFeatures(fragment.text, fragment.path);
            result.program = glsl::compileProgram(vertex, fragment);
        } catch (const std::exception& e) {
            result.error = e.what();
        }
        result.compileMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        {
            std::lock_guard lock(shared->mutex);
            shared->result = std::move(result);
            shared->done = true;
        }
        std::lock_guard lock(runningMutex);
        --runningCount;
        runningChanged.notify_all();
    }).detach();
}

BackgroundCompile::~BackgroundCompile() = default;

std::optional<BackgroundCompile::Result> BackgroundCompile::take() {
    std::lock_guard lock(shared_->mutex);
    if (!shared_->done) return std::nullopt;
    shared_->done = false;
    return std::move(shared_->result);
}

double BackgroundCompile::secondsRunning() const {
    return std::chrono::duration<double>(Clock::now() - start_).count();
}

bool BackgroundCompile::waitForAll(double seconds) {
    std::unique_lock lock(runningMutex);
    return runningChanged.wait_for(lock, std::chrono::duration<double>(seconds),
                                   [] { return runningCount == 0; });
}

}  // namespace crystals
