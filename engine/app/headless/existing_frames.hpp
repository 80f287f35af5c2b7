// --skip-existing: the frames of a pattern's range whose files are already complete, found
// before anything is rendered, so that the render loop draws only the others. A file is kept
// when it is a complete PNG of the run's size in the format crystals writes (io/png_check);
// one that exists but is not (truncated, corrupt, another size) is rendered again, with a
// warning naming it. The temporaries that a killed run left for the range's frames are removed
// first, those of live processes left alone (files/temporary_sweep).
#pragma once

#include <cstdint>
#include <vector>

namespace crystals {

class Log;
struct Options;

class ExistingFrames {
  public:
    // Keeps nothing without --skip-existing. Checks the range's files on the encoder threads'
    // count of threads; logs the count kept.
    ExistingFrames(const Options& o, const Log& log);

    bool kept(uint32_t frame) const {
        return frame >= first_ && frame - first_ < kept_.size() && kept_[frame - first_];
    }
    uint32_t count() const { return count_; }

  private:
    uint32_t first_ = 0;
    std::vector<bool> kept_;
    uint32_t count_ = 0;
};

}  // namespace crystals
