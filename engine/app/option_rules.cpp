#include "app/option_rules.hpp"

#include "app/crystal_keys.hpp"
#include "app/frame_pattern.hpp"
#include "app/options.hpp"
#include "app/usage_error.hpp"

namespace crystals {

void checkOptionRules(const Options& o) {
    const bool window = !o.headless && !o.benchmark && !o.listGpus;
    if (!window && !o.listGpus && !o.script.empty())
        throw UsageError("--script drives the window; off screen, --events presses " +
                         crystalKeyList() + " by frame");
    if (window && o.outGiven && !o.framesGiven && !isFramePattern(o.out))
        throw UsageError(
            "--out: in the window the frame written is the last of --frames N; add "
            "--frames, or give a pattern such as frame-%04d.png for every frame");
}

}  // namespace crystals
