// --out as PNG: every frame of a pattern (frame-%04d.png), else the last one (a file, standard
// output or a descriptor), each named in the log or, for a pattern, all of them in one line at
// the end.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include <vector>

#include "cli/output_target.hpp"
#include "io/png_text.hpp"

namespace crystals {

class Log;

// "1 frame", "N frames": the count the lines that report outputs give.
std::string frameCount(uint32_t frames);

class FrameOutput {
  public:
    // `target`: a PNG kind (not a video). `frames`: how many frames the run draws, if known;
    // one file is the last of them (none written when unknown).
    FrameOutput(OutputTarget target, std::optional<uint32_t> frames, const Log& log);

    // Fails (crystals::Error naming the path) when the first file, that of `firstFrame` for a
    // pattern, cannot be created, so that a run fails before it renders.
    void checkWritable(uint32_t firstFrame = 0) const;
    // What drew the frames (app/provenance.hpp), before the first write(): each PNG carries it
    // with its frame's number and size.
    void setProvenance(std::vector<PngTextField> fields) { provenance_ = std::move(fields); }
    // Whether frame `frame` is written.
    bool wants(uint32_t frame) const;
    // Frame `frame`'s PNG, renamed into place (and logged) only once it is complete.
    void write(uint32_t frame, uint32_t width, uint32_t height, std::span<const uint8_t> rgba,
               bool bottomUp) const;
    // The same of rows filtered by io/png_encode's filterPngRows.
    void writeFiltered(uint32_t frame, uint32_t width, uint32_t height,
                       std::span<const uint8_t> filtered) const;
    // After `framesDrawn` frames: a pattern's summary line.
    void finish(uint32_t framesDrawn) const;

  private:
    std::string pathOf(uint32_t frame) const;

    OutputTarget target_;
    std::optional<uint32_t> frames_;
    const Log* log_;
    std::vector<PngTextField> provenance_;
};

}  // namespace crystals
