#include "app/frame_output.hpp"

#include "cli/frame_pattern.hpp"
#include "core/log.hpp"
#include "io/png.hpp"

namespace crystals {

FrameOutput::FrameOutput(std::string out, std::optional<uint32_t> frames, const Log& log)
    : out_(std::move(out)), pattern_(isFramePattern(out_)), frames_(frames), log_(&log) {}

void FrameOutput::checkWritable(uint32_t firstFrame) const {
    crystals::checkWritable(framePath(out_, firstFrame));
}

bool FrameOutput::wants(uint32_t frame) const {
    return pattern_ || (frames_ && frame + 1 == *frames_);
}

void FrameOutput::write(uint32_t frame, uint32_t width, uint32_t height,
                        std::span<const uint8_t> rgba, bool bottomUp) const {
    const std::string path = framePath(out_, frame);
    writePng(path, width, height, rgba, bottomUp);
    if (!pattern_) log_->normal("wrote " + path);
}

void FrameOutput::finish(uint32_t framesDrawn) const {
    if (pattern_ && framesDrawn > 0)
        log_->normal("wrote " + std::to_string(framesDrawn) + " frames as " + out_);
}

}  // namespace crystals
