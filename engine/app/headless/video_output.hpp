// --out anim.mp4 | .webm | .gif: raw RGBA frames streamed on a pipe to the ffmpeg program at
// 60 frames/s. ffmpeg writes a temporary file in the destination's folder (a link's target's;
// the container named with -f), renamed over the destination (files::Output) only once ffmpeg
// has exited 0 without reporting an error; on any failure or interruption it is removed and any
// old file is left as it was.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "app/headless/encoder_process.hpp"
#include "cli/output_target.hpp"
#include "core/non_copyable.hpp"

namespace files {
class Output;
}

namespace crystals {

class VideoOutput : NonMovable {
  public:
    // Starts ffmpeg; throws crystals::Error naming the Debian package when it is not in PATH,
    // and for a destination that cannot be written. mp4 and webm need an even width and height.
    VideoOutput(const std::string& path, VideoContainer container, uint32_t width, uint32_t height);
    // Unless finished: ffmpeg stopped, the temporary removed.
    ~VideoOutput();

    // One frame, rows bottom-up (GL order). Throws crystals::Error quoting ffmpeg when it
    // ended, Interrupted when a signal came while ffmpeg did not read.
    void write(std::span<const uint8_t> rgba);
    // Closes the stream, waits for ffmpeg and renames the file into place; throws
    // crystals::Error quoting ffmpeg when it failed, Interrupted on a signal.
    void finish();

  private:
    [[noreturn]] void fail(const std::string& what, int status);

    std::string path_;
    std::unique_ptr<files::Output> file_;
    std::optional<EncoderProcess> ffmpeg_;  // before file_ goes: it writes the temporary
};

}  // namespace crystals
