// --out: the frames a run writes as PNG, every frame of a pattern (frame-%04d.png), else the
// last one, each named in the log or, for a pattern, all of them in one line at the end.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace crystals {

class Log;

class FrameOutput {
  public:
    // `frames`: how many frames the run draws, if known; one file is the last of them (none
    // written when unknown).
    FrameOutput(std::string out, std::optional<uint32_t> frames, const Log& log);

    // Fails (crystals::Error naming the path) when the first file, that of `firstFrame` for a
    // pattern, cannot be created, so that a run fails before it renders.
    void checkWritable(uint32_t firstFrame = 0) const;
    // Whether frame `frame` is written.
    bool wants(uint32_t frame) const;
    void write(uint32_t frame, uint32_t width, uint32_t height, std::span<const uint8_t> rgba,
               bool bottomUp) const;
    // After `framesDrawn` frames: a pattern's summary line.
    void finish(uint32_t framesDrawn) const;

  private:
    std::string out_;
    bool pattern_;
    std::optional<uint32_t> frames_;
    const Log* log_;
};

}  // namespace crystals
