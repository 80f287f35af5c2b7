#include "app/sequence_output.hpp"

#include "app/interrupt.hpp"
#include "cli/options.hpp"
#include "core/log.hpp"
#include "io/png_encode.hpp"
#include "render/gl_conventions.hpp"

namespace crystals {

SequenceOutput::SequenceOutput(const Options& o, const Log& log)
    : log_(&log), path_(o.out.path), width_(o.width), height_(o.height) {
    const size_t frameBytes = size_t{o.width} * o.height * 4;
    switch (o.out.kind) {
        case OutputKind::Video:
            video_ = std::make_unique<VideoOutput>(o.out.path, o.out.container, o.width, o.height);
            queue_.emplace(1, queueCapacity(frameBytes, 1),
                           [this](const QueuedFrame& f) { video_->write(f.bytes); });
            return;
        case OutputKind::PngPattern: {
            files_.emplace(o.out, o.firstFrame + o.frames, log);
            files_->checkWritable(o.firstFrame);
            const unsigned threads = encoderThreads();
            queue_.emplace(
                threads, queueCapacity(frameBytes, threads),
                [this](const QueuedFrame& f) {
                    files_->writeFiltered(f.frame, width_, height_, f.bytes);
                },
                EncoderQueue::Priority::Background,
                [this](std::span<const uint8_t> rgba, std::vector<uint8_t>& into) {
                    filterPngRows(width_, height_, rgba, gl::kImagesBottomUp, into);
                });
            return;
        }
        case OutputKind::PngFile:
        case OutputKind::StandardOutput:
        case OutputKind::Descriptor:
            files_.emplace(o.out, o.firstFrame + o.frames, log);  // written in the render loop
            files_->checkWritable();
            return;
    }
}

SequenceOutput::~SequenceOutput() = default;

void SequenceOutput::setProvenance(std::vector<PngTextField> fields) {
    if (files_) files_->setProvenance(std::move(fields));
}

bool SequenceOutput::wants(uint32_t frame) const {
    return video_ || files_->wants(frame);
}

void SequenceOutput::take(uint32_t frame, std::span<const uint8_t> rgba) {
    try {
        if (queue_)
            queue_->push(frame, rgba);
        else
            files_->write(frame, width_, height_, rgba, gl::kImagesBottomUp);
    } catch (const Interrupted&) {
        // The encoder's wait ended by a signal: the render loop sees it and stops.
    }
}

size_t SequenceOutput::pending() const {
    return queue_ ? queue_->pending() : 0;
}

bool SequenceOutput::complete() {
    try {
        if (queue_) queue_->drain();
        if (video_) video_->finish();
    } catch (const Interrupted&) {
        return false;
    }
    return true;
}

void SequenceOutput::report(uint32_t framesDrawn) const {
    if (video_)
        log_->normal("wrote " + frameCount(framesDrawn) + " to " + path_);
    else
        files_->finish(framesDrawn);
}

void SequenceOutput::interrupt() {
    if (video_) {
        queue_.reset();
        video_.reset();
        return;
    }
    try {
        if (queue_) queue_->drain();
    } catch (const Interrupted&) {
        // A writer waiting for a reader (a FIFO) or for room (a pipe) saw the signal: its
        // frame and those behind it are dropped.
    }
}

}  // namespace crystals
