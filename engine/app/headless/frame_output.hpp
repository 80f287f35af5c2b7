// --out as PNG: every frame of a pattern (frame-%04d.png), else the last one (a file, standard
// output or a descriptor), each named in the log or, for a pattern, all of them in one line at
// the end. One PNG's destination is resolved once, before any frame; each file of a pattern is
// resolved when it is written (a new name each frame: files/destination.hpp's policy per file).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "cli/output_target.hpp"
#include "files/destination.hpp"
#include "io/png_text.hpp"

namespace crystals {

class Log;

// "1 frame", "N frames": the count the lines that report outputs give.
std::string frameCount(uint32_t frames);

// A pattern's files (frame-%04d.png): every frame to a file of its own, resolved when it is
// written, and one line for all of them at the end.
class FramePngs {
  public:
    // Fails (crystals::Error naming the path) when the file of `firstFrame` cannot be created,
    // so that a run fails before it renders.
    FramePngs(std::string pattern, const Log& log, uint32_t firstFrame);

    // What drew the frames (app/shared/provenance.hpp), before the first write.
    void setProvenance(std::vector<PngTextField> fields) { provenance_ = std::move(fields); }
    // Frame `frame`'s PNG, renamed into place only once it is complete.
    void write(uint32_t frame, uint32_t width, uint32_t height, std::span<const uint8_t> rgba,
               bool bottomUp) const;
    // The same of rows filtered by io/png_encode's filterPngRows (a sequence's encoder threads).
    void writeFiltered(uint32_t frame, uint32_t width, uint32_t height,
                       std::span<const uint8_t> filtered) const;
    // After `framesDrawn` frames: the summary line.
    void finish(uint32_t framesDrawn) const;

  private:
    std::string pattern_;
    const Log* log_;
    std::vector<PngTextField> provenance_;
};

class FrameOutput {
  public:
    // `target`: a PNG kind (not a video). `frames`: how many frames the run draws, if known;
    // one file is the last of them (none written when unknown). Fails (crystals::Error naming
    // the path) when the first file, that of `firstFrame` for a pattern, cannot be created, so
    // that a run fails before it renders.
    FrameOutput(const OutputTarget& target, std::optional<uint32_t> frames, const Log& log,
                uint32_t firstFrame = 0);

    // What drew the frames (app/shared/provenance.hpp), before the first write(): each PNG carries
    // it with its frame's number and size.
    void setProvenance(std::vector<PngTextField> fields);
    // Whether frame `frame` is written.
    bool wants(uint32_t frame) const;
    // Frame `frame`'s PNG, renamed into place (and logged) only once it is complete.
    void write(uint32_t frame, uint32_t width, uint32_t height, std::span<const uint8_t> rgba,
               bool bottomUp) const;
    // After `framesDrawn` frames: a pattern's summary line.
    void finish(uint32_t framesDrawn) const;

  private:
    // The last frame, to a destination resolved when the output was made.
    struct LastFrame {
        std::string path;  // as the log names it
        files::Destination destination;
        std::optional<uint32_t> frames;
    };
    using Files = std::variant<LastFrame, FramePngs>;  // FramePngs: every frame
    static Files filesFor(const OutputTarget& target, std::optional<uint32_t> frames,
                          const Log& log, uint32_t firstFrame);

    Files files_;
    const Log* log_;
    std::vector<PngTextField> provenance_;  // LastFrame's; FramePngs keeps its own
};

}  // namespace crystals
