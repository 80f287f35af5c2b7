#include "app/headless/sequence_output.hpp"

#include <optional>
#include <string>

#include "app/headless/encoder_queue.hpp"
#include "app/headless/frame_output.hpp"
#include "app/headless/video_output.hpp"
#include "app/shared/interrupt.hpp"
#include "cli/options.hpp"
#include "core/log.hpp"
#include "io/png_encode.hpp"
#include "render/gl_conventions.hpp"

namespace crystals {

// Each kind of output does what SequenceOutput's operations say (sequence_output.hpp); take()
// and complete() may throw Interrupted, which SequenceOutput handles once for all of them.
class SequenceOutput::Kind {
  public:
    virtual ~Kind() = default;
    virtual void setProvenance(std::vector<PngTextField> /*fields*/) {}
    virtual bool wants(uint32_t frame) const = 0;
    virtual void take(uint32_t frame, std::span<const uint8_t> rgba) = 0;
    virtual size_t pending() const = 0;
    virtual void complete() = 0;
    virtual void report(uint32_t framesDrawn) const = 0;
    virtual void interrupt() = 0;
};

namespace {

// One PNG, the last frame, written in the render loop.
class LastPng final : public SequenceOutput::Kind {
  public:
    LastPng(const Options& o, const Log& log)
        : file_(o.output(), o.firstFrameNumber() + o.frameCount(), log),
          width_(o.width),
          height_(o.height) {}
    void setProvenance(std::vector<PngTextField> fields) override {
        file_.setProvenance(std::move(fields));
    }
    bool wants(uint32_t frame) const override { return file_.wants(frame); }
    void take(uint32_t frame, std::span<const uint8_t> rgba) override {
        file_.write(frame, width_, height_, rgba, gl::kImagesBottomUp);
    }
    size_t pending() const override { return 0; }
    void complete() override {}
    void report(uint32_t framesDrawn) const override { file_.finish(framesDrawn); }
    void interrupt() override {}

  private:
    FrameOutput file_;
    uint32_t width_, height_;
};

// A pattern's PNGs, encoded by a pool of threads below the render loop's priority.
class PngSequence final : public SequenceOutput::Kind {
  public:
    PngSequence(const Options& o, const Log& log)
        : files_(o.output().path, log, o.firstFrameNumber()),
          width_(o.width),
          height_(o.height),
          queue_(
              encoderThreads(), queueCapacity(size_t{o.width} * o.height * 4, encoderThreads()),
              [this](const QueuedFrame& f) {
                  files_.writeFiltered(f.frame, width_, height_, f.bytes);
              },
              EncoderQueue::Priority::Background,
              [this](std::span<const uint8_t> rgba, std::vector<uint8_t>& into) {
                  filterPngRows(width_, height_, rgba, gl::kImagesBottomUp, into);
              }) {}
    void setProvenance(std::vector<PngTextField> fields) override {
        files_.setProvenance(std::move(fields));
    }
    bool wants(uint32_t) const override { return true; }
    void take(uint32_t frame, std::span<const uint8_t> rgba) override { queue_.push(frame, rgba); }
    size_t pending() const override { return queue_.pending(); }
    void complete() override { queue_.drain(); }
    void report(uint32_t framesDrawn) const override { files_.finish(framesDrawn); }
    void interrupt() override {
        try {
            queue_.drain();
        } catch (const Interrupted&) {
            // A writer waiting for a reader (a FIFO) or for room (a pipe) saw the signal: its
            // frame and those behind it are dropped.
        }
    }

  private:
    FramePngs files_;
    uint32_t width_, height_;
    EncoderQueue queue_;  // after files_, which its threads write
};

// A video: every frame streamed to ffmpeg by one thread, in order.
class Video final : public SequenceOutput::Kind {
  public:
    Video(const Options& o, const Log& log)
        : log_(&log),
          path_(o.output().path),
          video_(std::in_place, o.output().path, o.output().container, o.width, o.height),
          queue_(std::in_place, 1, queueCapacity(size_t{o.width} * o.height * 4, 1),
                 [this](const QueuedFrame& f) { video_->write(f.bytes); }) {}
    bool wants(uint32_t) const override { return true; }
    void take(uint32_t frame, std::span<const uint8_t> rgba) override { queue_->push(frame, rgba); }
    size_t pending() const override { return queue_->pending(); }
    void complete() override {
        queue_->drain();
        video_->finish();
    }
    void report(uint32_t framesDrawn) const override {
        log_->normal("wrote " + frameCount(framesDrawn) + " to " + path_);
    }
    // Discarded: the queue's thread stopped, then ffmpeg, and its temporary removed.
    void interrupt() override {
        queue_.reset();
        video_.reset();
    }

  private:
    const Log* log_;
    std::string path_;
    std::optional<VideoOutput> video_;
    std::optional<EncoderQueue> queue_;  // destroyed before video_, which its thread writes
};

std::unique_ptr<SequenceOutput::Kind> outputFor(const Options& o, const Log& log) {
    switch (o.output().kind) {
        case OutputKind::Video:
            return std::make_unique<Video>(o, log);
        case OutputKind::PngPattern:
            return std::make_unique<PngSequence>(o, log);
        case OutputKind::PngFile:
        case OutputKind::StandardOutput:
        case OutputKind::Descriptor:
            break;
    }
    return std::make_unique<LastPng>(o, log);
}

}  // namespace

SequenceOutput::SequenceOutput(const Options& o, const Log& log) : kind_(outputFor(o, log)) {}

SequenceOutput::~SequenceOutput() = default;

void SequenceOutput::setProvenance(std::vector<PngTextField> fields) {
    kind_->setProvenance(std::move(fields));
}

bool SequenceOutput::wants(uint32_t frame) const {
    return kind_->wants(frame);
}

void SequenceOutput::take(uint32_t frame, std::span<const uint8_t> rgba) {
    try {
        kind_->take(frame, rgba);
    } catch (const Interrupted&) {
        // The encoder's wait ended by a signal: the render loop sees it and stops.
    }
}

size_t SequenceOutput::pending() const {
    return kind_->pending();
}

bool SequenceOutput::complete() {
    try {
        kind_->complete();
    } catch (const Interrupted&) {
        return false;
    }
    return true;
}

void SequenceOutput::report(uint32_t framesDrawn) const {
    kind_->report(framesDrawn);
}

void SequenceOutput::interrupt() {
    kind_->interrupt();
}

}  // namespace crystals
