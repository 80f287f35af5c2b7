#include "app/headless/frame_output.hpp"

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

FramePngs::FramePngs(std::string pattern, const Log& log, uint32_t firstFrame)
    : pattern_(std::move(pattern)), log_(&log) {
    checkedFirst(files::framePath(pattern_, firstFrame));  // the others when they are written
}

void FramePngs::write(uint32_t frame, uint32_t width, uint32_t height,
                      std::span<const uint8_t> rgba, bool bottomUp) const {
    writePng(files::framePath(pattern_, frame), width, height, rgba, bottomUp,
             frameFields(provenance_, frame, width, height));
}

void FramePngs::writeFiltered(uint32_t frame, uint32_t width, uint32_t height,
                              std::span<const uint8_t> filtered) const {
    writeFilteredPng(files::framePath(pattern_, frame), width, height, filtered,
                     frameFields(provenance_, frame, width, height));
}

void FramePngs::finish(uint32_t framesDrawn) const {
    if (framesDrawn > 0) log_->normal("wrote " + frameCount(framesDrawn) + " as " + pattern_);
}

FrameOutput::FrameOutput(const OutputTarget& target, std::optional<uint32_t> frames, const Log& log,
                         uint32_t firstFrame)
    : files_(filesFor(target, frames, log, firstFrame)), log_(&log) {}

FrameOutput::Files FrameOutput::filesFor(const OutputTarget& target, std::optional<uint32_t> frames,
                                         const Log& log, uint32_t firstFrame) {
    if (target.kind != OutputKind::PngPattern)
        return LastFrame{target.path, checkedFirst(target.path), frames};
    return Files(std::in_place_type<FramePngs>, target.path, log, firstFrame);
}

void FrameOutput::setProvenance(std::vector<PngTextField> fields) {
    if (auto* every = std::get_if<FramePngs>(&files_))
        every->setProvenance(std::move(fields));
    else
        provenance_ = std::move(fields);
}

bool FrameOutput::wants(uint32_t frame) const {
    const auto* last = std::get_if<LastFrame>(&files_);
    return !last || (last->frames && frame + 1 == *last->frames);
}

void FrameOutput::write(uint32_t frame, uint32_t width, uint32_t height,
                        std::span<const uint8_t> rgba, bool bottomUp) const {
    const auto* last = std::get_if<LastFrame>(&files_);
    if (!last) return std::get<FramePngs>(files_).write(frame, width, height, rgba, bottomUp);
    // Throws before any rename when it fails.
    writePng(last->destination, width, height, rgba, bottomUp,
             frameFields(provenance_, frame, width, height));
    log_->normal("wrote " + last->path);
}

void FrameOutput::finish(uint32_t framesDrawn) const {
    if (const auto* every = std::get_if<FramePngs>(&files_)) every->finish(framesDrawn);
}

}  // namespace crystals
