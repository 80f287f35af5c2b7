#include "app/sequence_output.hpp"

#include "cli/frame_pattern.hpp"
#include "cli/options.hpp"
#include "core/log.hpp"
#include "render/gl_conventions.hpp"

namespace crystals {

SequenceOutput::SequenceOutput(const Options& o, const Log& log)
    : log_(&log),
      path_(o.out),
      width_(o.width),
      height_(o.height),
      files_(o.out, o.firstFrame + o.frames, log) {
    const size_t frameBytes = size_t{o.width} * o.height * 4;
    if (isVideoPath(o.out)) {
        video_ = std::make_unique<VideoOutput>(o.out, o.width, o.height);
        queue_.emplace(1, queueCapacity(frameBytes, 1),
                       [this](const QueuedFrame& f) { video_->write(f.rgba); });
        return;
    }
    files_.checkWritable(o.firstFrame);
    if (isFramePattern(o.out)) {
        const unsigned threads = encoderThreads();
        queue_.emplace(
            threads, queueCapacity(frameBytes, threads),
            [this](const QueuedFrame& f) {
                files_.write(f.frame, width_, height_, f.rgba, gl::kImagesBottomUp);
            },
            EncoderQueue::Priority::Background);
    }
}

SequenceOutput::~SequenceOutput() = default;

bool SequenceOutput::wants(uint32_t frame) const {
    return video_ || files_.wants(frame);
}

void SequenceOutput::take(uint32_t frame, std::span<const uint8_t> rgba) {
    if (queue_)
        queue_->push(frame, rgba);
    else
        files_.write(frame, width_, height_, rgba, gl::kImagesBottomUp);
}

size_t SequenceOutput::pending() const {
    return queue_ ? queue_->pending() : 0;
}

void SequenceOutput::finish(uint32_t framesDrawn) {
    if (queue_) queue_->drain();
    if (video_) {
        video_->finish();
        log_->normal("wrote " + std::to_string(framesDrawn) + " frames to " + path_);
        return;
    }
    files_.finish(framesDrawn);
}

void SequenceOutput::interrupt() {
    if (video_) {
        queue_.reset();
        video_.reset();
        return;
    }
    if (queue_) queue_->drain();
}

}  // namespace crystals
