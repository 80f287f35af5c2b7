#include "app/frame_output.hpp"

#include "app/provenance.hpp"
#include "cli/frame_pattern.hpp"
#include "cli/option_wording.hpp"
#include "core/log.hpp"
#include "io/png.hpp"

namespace crystals {

std::string frameCount(uint32_t frames) {
    return std::to_string(frames) + (frames == 1 ? " frame" : " frames");
}

FrameOutput::FrameOutput(OutputTarget target, std::optional<uint32_t> frames, const Log& log)
    : target_(std::move(target)), frames_(frames), log_(&log) {}

std::string FrameOutput::pathOf(uint32_t frame) const {
    return target_.kind == OutputKind::PngPattern ? framePath(target_.path, frame) : target_.path;
}

void FrameOutput::checkWritable(uint32_t firstFrame) const {
    // A terminal is refused as resgen refuses one: a usage error (exit 2), nothing drawn.
    wordedAs<TerminalRefused, UsageError>("--out: ",
                                          [&] { crystals::checkWritable(pathOf(firstFrame)); });
}

bool FrameOutput::wants(uint32_t frame) const {
    return target_.kind == OutputKind::PngPattern || (frames_ && frame + 1 == *frames_);
}

void FrameOutput::write(uint32_t frame, uint32_t width, uint32_t height,
                        std::span<const uint8_t> rgba, bool bottomUp) const {
    const std::string path = pathOf(frame);
    // Throws before any rename when it fails.
    writePng(path, width, height, rgba, bottomUp, frameFields(provenance_, frame, width, height));
    if (target_.kind != OutputKind::PngPattern) log_->normal("wrote " + path);
}

void FrameOutput::writeFiltered(uint32_t frame, uint32_t width, uint32_t height,
                                std::span<const uint8_t> filtered) const {
    const std::string path = pathOf(frame);
    writeFilteredPng(path, width, height, filtered, frameFields(provenance_, frame, width, height));
    if (target_.kind != OutputKind::PngPattern) log_->normal("wrote " + path);
}

void FrameOutput::finish(uint32_t framesDrawn) const {
    if (target_.kind == OutputKind::PngPattern && framesDrawn > 0)
        log_->normal("wrote " + frameCount(framesDrawn) + " as " + target_.path);
}

}  // namespace crystals
