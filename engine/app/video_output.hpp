// --out anim.mp4 | .webm | .gif: raw RGBA frames streamed on a pipe to the ffmpeg program at
// 60 frames/s. ffmpeg writes a temporary file in the destination's folder (a link's target's),
// renamed over the destination once ffmpeg has ended well (files::Output); on any failure or
// interruption it is removed.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace files {
class Output;
}

namespace crystals {

class VideoOutput {
  public:
    // Starts ffmpeg; throws crystals::Error naming the Debian package when it is not in PATH,
    // and for a destination that cannot be written. mp4 and webm need an even width and height.
    VideoOutput(const std::string& path, uint32_t width, uint32_t height);
    // Unless finished: ffmpeg stopped, the temporary removed.
    ~VideoOutput();
    VideoOutput(const VideoOutput&) = delete;
    VideoOutput& operator=(const VideoOutput&) = delete;

    // One frame, rows bottom-up (GL order). Throws crystals::Error naming ffmpeg when it ended.
    void write(std::span<const uint8_t> rgba);
    // Closes the stream, waits for ffmpeg and renames the file into place; throws naming
    // ffmpeg when it failed.
    void finish();

  private:
    void stopEncoder();

    std::string path_;
    std::unique_ptr<files::Output> file_;
    int pipe_ = -1;  // ffmpeg's standard input
    pid_t ffmpeg_ = -1;
};

}  // namespace crystals
