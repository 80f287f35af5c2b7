#include "app/headless/frame_output.hpp"

#include <stdexcept>

#include "app/shared/provenance.hpp"
#include "cli/option_wording.hpp"
#include "core/log.hpp"
#include "files/frame_pattern.hpp"
#include "io/png.hpp"

namespace crystals {
namespace {

// A terminal is refused as resgen refuses one: a usage error (exit 2), nothing drawn.
files::Destination checkedFirst(const std::string& path) {
    return wordedAs<TerminalRefused, UsageError>("--out: ",
                                                 [&] { return crystals::checkWritable(path); });
}

}  // namespace

std::string frameCount(uint32_t frames) {
    return std::to_string(frames) + (frames == 1 ? " frame" : " frames");
}

FrameOutput::FrameOutput(const OutputTarget& target, std::optional<uint32_t> frames, const Log& log,
                         uint32_t firstFrame)
    : files_(filesFor(target, frames, firstFrame)), log_(&log) {}

FrameOutput::Files FrameOutput::filesFor(const OutputTarget& target, std::optional<uint32_t> frames,
                                         uint32_t firstFrame) {
    if (target.kind != OutputKind::PngPattern)
        return LastFrame{target.path, checkedFirst(target.path), frames};
    checkedFirst(files::framePath(target.path, firstFrame));  // the others when they are written
    return EveryFrame{target.path};
}

bool FrameOutput::wants(uint32_t frame) const {
    const auto* last = std::get_if<LastFrame>(&files_);
    return !last || (last->frames && frame + 1 == *last->frames);
}

void FrameOutput::write(uint32_t frame, uint32_t width, uint32_t height,
                        std::span<const uint8_t> rgba, bool bottomUp) const {
    const std::vector<PngTextField> text = frameFields(provenance_, frame, width, height);
    // Throws before any rename when it fails.
    if (const auto* last = std::get_if<LastFrame>(&files_)) {
        writePng(last->destination, width, height, rgba, bottomUp, text);
        log_->normal("wrote " + last->path);
    } else {
        writePng(files::framePath(std::get<EveryFrame>(files_).pattern, frame), width, height, rgba,
                 bottomUp, text);
    }
}

void FrameOutput::writeFiltered(uint32_t frame, uint32_t width, uint32_t height,
                                std::span<const uint8_t> filtered) const {
    const std::vector<PngTextField> text = frameFields(provenance_, frame, width, height);
    if (std::holds_alternative<LastFrame>(files_))  // the sequence's encoder threads only
        throw std::logic_error("FrameOutput::writeFiltered: not a pattern's output");
    writeFilteredPng(files::framePath(std::get<EveryFrame>(files_).pattern, frame), width, height,
                     filtered, text);
}

void FrameOutput::finish(uint32_t framesDrawn) const {
    if (const auto* every = std::get_if<EveryFrame>(&files_); every && framesDrawn > 0)
        log_->normal("wrote " + frameCount(framesDrawn) + " as " + every->pattern);
}

}  // namespace crystals
