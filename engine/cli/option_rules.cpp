#include "cli/option_rules.hpp"

#include "cli/crystal_keys.hpp"
#include "cli/frame_pattern.hpp"
#include "cli/options.hpp"
#include "cli/usage_error.hpp"

#include <cstdint>
#include <limits>
#include <string>

namespace crystals {

void checkOptionRules(const Options& o) {
    if (o.exportAssets) {
        const char* other = o.headless    ? "--headless"
                            : o.benchmark ? "--benchmark"
                            : o.listGpus  ? "--list-gpus"
                            : o.outGiven  ? "--out"
                            : o.assets    ? "--assets"
                                          : nullptr;
        if (other)
            throw UsageError(std::string("--export-assets writes the built-in assets and exits; "
                                         "it does not combine with ") +
                             other);
    }
    const bool window = !o.headless && !o.benchmark && !o.listGpus;
    if (!window && !o.listGpus && !o.script.empty())
        throw UsageError("--script drives the window; off screen, --events presses " +
                         crystalKeyList() + " by frame");
    if (window && o.outGiven && !o.framesGiven && !isFramePattern(o.out))
        throw UsageError(
            "--out: in the window the frame written is the last of --frames N; add "
            "--frames, or give a pattern such as frame-%04d.png for every frame");
    if (window && o.outGiven && isVideoPath(o.out))
        throw UsageError("--out " + o.out +
                         ": videos are written by --headless runs; the window writes PNGs");
    if (o.firstFrameGiven) {
        if (window)
            throw UsageError("--first-frame: for --headless runs (the window starts at frame 0)");
        if (!o.benchmark && !isFramePattern(o.out) && !isVideoPath(o.out))
            throw UsageError("--first-frame: --out \"" + o.out +
                             "\" is one PNG; a piece of a sequence needs a pattern such as "
                             "frame-%04d.png (or a video)");
        if (uint64_t{o.firstFrame} + o.frames - 1 > std::numeric_limits<uint32_t>::max())
            throw UsageError("--first-frame " + std::to_string(o.firstFrame) + " with --frames " +
                             std::to_string(o.frames) + ": the last frame number would exceed " +
                             std::to_string(std::numeric_limits<uint32_t>::max()));
    }
}

}  // namespace crystals
