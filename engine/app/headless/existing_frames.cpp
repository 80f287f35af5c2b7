#include "app/headless/existing_frames.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>

#include "app/headless/encoder_queue.hpp"
#include "cli/options.hpp"
#include "core/log.hpp"
#include "files/error.hpp"
#include "files/frame_pattern.hpp"
#include "files/read.hpp"
#include "files/temporary_sweep.hpp"
#include "io/png_check.hpp"

namespace crystals {
namespace {

// A frame's file: absent, complete, or what is wrong with it.
struct Verdict {
    bool exists = false;
    std::optional<std::string> problem;
};

Verdict checkFrame(const std::string& path, uint32_t width, uint32_t height) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 && errno == ENOENT) return {};
    // Literal-coded rows take less than twice their bytes: anything larger is not our frame.
    const uint64_t limit = uint64_t{width} * height * 4 * 2 + (1u << 20);
    try {
        const std::vector<std::byte> bytes = files::readRegularFile(path, limit);
        return {true, framePngProblem(bytes, width, height)};
    } catch (const files::Error& e) {
        return {true, "it cannot be read: " + e.cause()};
    } catch (const std::exception& e) {  // out of memory
        return {true, e.what()};
    }
}

// The verdicts of frames first .. first + count - 1, checked by `threads` threads.
std::vector<Verdict> checkRange(const Options& o, unsigned threads) {
    std::vector<Verdict> verdicts(o.frameCount());
    std::atomic<uint32_t> next{0};
    const auto work = [&] {
        for (uint32_t i; (i = next++) < o.frameCount();)
            verdicts[i] = checkFrame(files::framePath(o.output().path, o.firstFrameNumber() + i),
                                     o.width, o.height);
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    return verdicts;
}

void removeStaleTemporaries(const Options& o, const Log& log) {
    std::vector<std::filesystem::path> destinations;
    for (uint32_t i = 0; i < o.frameCount(); ++i)
        destinations.emplace_back(files::framePath(o.output().path, o.firstFrameNumber() + i));
    const files::TemporarySweep sweep = files::sweepTemporaries(destinations);
    if (sweep.removed > 0)
        log.info("--skip-existing: removed " + std::to_string(sweep.removed) +
                 " temporary file(s) of this range that a killed run left");
    if (sweep.held > 0)
        log.info("--skip-existing: left " + std::to_string(sweep.held) +
                 " temporary file(s) of this range that a running process is writing");
    for (const std::string& untested : sweep.untested)
        log.warning("--skip-existing: left " + untested);
}

}  // namespace

ExistingFrames::ExistingFrames(const Options& o, const Log& log) : first_(o.firstFrameNumber()) {
    if (!o.skipExisting) return;
    removeStaleTemporaries(o, log);
    const std::vector<Verdict> verdicts =
        checkRange(o, std::min<unsigned>(encoderThreads(), o.frameCount()));
    kept_.resize(o.frameCount());
    for (uint32_t i = 0; i < o.frameCount(); ++i) {
        const Verdict& v = verdicts[i];
        kept_[i] = v.exists && !v.problem;
        count_ += kept_[i] ? 1 : 0;
        if (v.problem)
            log.warning(files::framePath(o.output().path, o.firstFrameNumber() + i) +
                        " is not a complete frame (" + *v.problem + "): rendering it again");
    }
    log.normal("--skip-existing: kept " + std::to_string(count_) + " of " +
               std::to_string(o.frameCount()) + " frames (complete " + std::to_string(o.width) +
               "x" + std::to_string(o.height) + " PNGs on disk); rendering " +
               std::to_string(o.frameCount() - count_));
}

}  // namespace crystals
