// Where a headless run's frames go (--out): one PNG written in the render loop (the last
// frame), a PNG pattern encoded by a pool of threads, or a video streamed to ffmpeg by one
// thread; both through a bounded EncoderQueue, so that writing overlaps rendering. One class
// per kind, behind SequenceOutput::Kind (sequence_output.cpp).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/non_copyable.hpp"
#include "io/png_text.hpp"

namespace crystals {

class Log;
struct Options;

class SequenceOutput : NonMovable {
  public:
    // Fails (crystals::Error) before any rendering when the output cannot be written or
    // ffmpeg is missing.
    SequenceOutput(const Options& o, const Log& log);
    ~SequenceOutput();

    // What drew the frames (app/shared/provenance.hpp), before the first take(); a video has none.
    void setProvenance(std::vector<PngTextField> fields);
    bool wants(uint32_t frame) const;
    // Frame `frame`'s pixels, rows bottom-up; waits while the encoders are behind (a wait that
    // SIGINT or SIGTERM ends drops the frame: the render loop stops on the signal).
    void take(uint32_t frame, std::span<const uint8_t> rgba);
    // Frames taken and not yet on disk (or in ffmpeg).
    size_t pending() const;
    // Every frame taken is written; a video is complete and renamed into place. Throws
    // crystals::Error when a writer failed (nothing incomplete is left or logged); false when
    // a signal ended the wait (then interrupt()).
    bool complete();
    // After complete(): the line that names what was written ("wrote N frames ...").
    void report(uint32_t framesDrawn) const;
    // After a signal: the PNGs already taken are written, but for those that would wait for a
    // reader or for room (a FIFO, a pipe); a video is discarded (no file).
    void interrupt();

    class Kind;  // the operations above, one implementation per kind of output

  private:
    std::unique_ptr<Kind> kind_;
};

}  // namespace crystals
