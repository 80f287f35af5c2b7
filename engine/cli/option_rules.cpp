#include "cli/option_rules.hpp"

#include "cli/crystal_keys.hpp"
#include "cli/options.hpp"
#include "cli/output_target.hpp"
#include "cli/usage_error.hpp"

#include <cstdint>
#include <limits>
#include <string>

namespace crystals {
namespace {

// What --out is when it is not a pattern, for --skip-existing's refusal.
std::string outputDescription(const Options& o) {
    if (!o.out) return "without --out the run writes one PNG (" + o.output().path + ")";
    const std::string out = "--out \"" + o.output().path + "\" is ";
    switch (o.output().kind) {
        case OutputKind::Video:
            return out + "a video, written whole";
        case OutputKind::StandardOutput:
            return out + "standard output";
        case OutputKind::Descriptor:
            return out + "a descriptor";
        case OutputKind::PngFile:
        case OutputKind::PngPattern:
            break;
    }
    return out + "one PNG";
}

// --skip-existing keeps the files of a pattern: any other output is refused.
void checkSkipExisting(const Options& o, bool window) {
    if (!o.skipExisting || o.listGpus) return;
    const std::string needs = "--headless with --out a pattern such as frame-%04d.png";
    if (o.benchmark)
        throw UsageError(
            "--skip-existing: --benchmark writes no files; keeping the frames that "
            "exist needs " +
            needs);
    if (window)
        throw UsageError(
            "--skip-existing: the window draws every frame; keeping the frames that "
            "exist needs " +
            needs);
    if (o.output().kind != OutputKind::PngPattern)
        throw UsageError("--skip-existing: " + outputDescription(o) +
                         "; keeping the frames that exist needs a pattern such as "
                         "frame-%04d.png");
}

// mp4 and webm (4:2:0) need an even width and height: refused before any device is made.
void checkVideoSize(const Options& o) {
    if (o.output().kind != OutputKind::Video || o.output().container == VideoContainer::Gif) return;
    if (o.width % 2 == 0 && o.height % 2 == 0) return;
    throw UsageError("--size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                     " with --out " + o.output().path + ": " + containerName(o.output().container) +
                     " video needs an even width and height");
}

}  // namespace

void checkOptionRules(const Options& o) {
    if (o.exportAssets) {
        const char* other = o.headless    ? "--headless"
                            : o.benchmark ? "--benchmark"
                            : o.listGpus  ? "--list-gpus"
                            : o.out       ? "--out"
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
    if (window && o.progress)
        throw UsageError(
            "--progress: for --headless and --benchmark runs (the window shows "
            "frames/s in its title and overlay)");
    if (o.benchmark && o.out)
        throw UsageError("--out " + o.out->path +
                         ": --benchmark takes no --out (it writes no file; it prints its frame "
                         "times on standard output)");
    if (window && o.out && o.out->kind == OutputKind::Video)
        throw UsageError("--out " + o.out->path +
                         ": videos are written by --headless runs; the window writes PNGs");
    if (window && o.out && !o.frames && o.out->kind != OutputKind::PngPattern)
        throw UsageError(
            "--out: in the window the frame written is the last of --frames N; add "
            "--frames, or give a pattern such as frame-%04d.png for every frame");
    if (window && o.turn)
        throw UsageError(
            "--turn: for --headless and --benchmark runs (in the window, --script "
            "drag=DX:DY@K turns the camera)");
    if (o.firstFrame) {
        if (window)
            throw UsageError("--first-frame: for --headless runs (the window starts at frame 0)");
        if (!o.benchmark && o.output().onePng())
            throw UsageError("--first-frame: --out \"" + o.output().path +
                             "\" is one PNG; a piece of a sequence needs a pattern such as "
                             "frame-%04d.png (or a video)");
        if (uint64_t{*o.firstFrame} + o.frameCount() - 1 > std::numeric_limits<uint32_t>::max())
            throw UsageError("--first-frame " + std::to_string(*o.firstFrame) + " with --frames " +
                             std::to_string(o.frameCount()) +
                             ": the last frame number would exceed " +
                             std::to_string(std::numeric_limits<uint32_t>::max()));
    }
    checkSkipExisting(o, window);
    checkVideoSize(o);
}

}  // namespace crystals
