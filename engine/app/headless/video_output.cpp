#include "app/headless/video_output.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/errno_text.hpp"
#include "core/error.hpp"
#include "files/output.hpp"

namespace crystals {
namespace {

// ffmpeg's path in PATH, or empty.
std::string findFfmpeg() {
    const char* path = std::getenv("PATH");
    std::string dirs = path ? path : "";
    size_t begin = 0;
    while (begin <= dirs.size()) {
        const size_t end = std::min(dirs.find(':', begin), dirs.size());
        const std::string dir = end > begin ? dirs.substr(begin, end - begin) : ".";
        const std::string candidate = dir + "/ffmpeg";
        struct stat st {};
        if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
            ::access(candidate.c_str(), X_OK) == 0)
            return candidate;
        begin = end + 1;
    }
    return "";
}

// The encoder settings of each container: quick encodes of good quality, frames flipped to
// top-down rows. A GIF's delays are in hundredths of a second and browsers slow down any below
// 2, so it is resampled to 50 frames/s; its one palette is made from the first frame (not from
// all of them, which ffmpeg would hold in memory), so that the GIF encoder stores each frame
// as the rectangle that changed.
std::vector<std::string> codecArguments(VideoContainer container) {
    if (container == VideoContainer::Mp4)
        return {"-vf",      "vflip", "-c:v", "libx264",  "-preset",
                "veryfast", "-crf",  "18",   "-pix_fmt", "yuv420p"};
    if (container == VideoContainer::Webm)
        return {"-vf",       "vflip", "-c:v",     "libvpx-vp9", "-deadline", "realtime",
                "-cpu-used", "8",     "-row-mt",  "1",          "-crf",      "30",
                "-b:v",      "0",     "-pix_fmt", "yuv420p"};
    return {"-vf", "vflip,fps=50,split[a][b];[a]trim=end_frame=1,palettegen[p];[b][p]paletteuse"};
}

// ffmpeg's command line: raw RGBA frames on standard input to `file` in `container`. -xerror
// makes an error writing the file (a full disk) exit non-zero: without it ffmpeg 5 reports
// "Error writing trailer" and exits 0.
std::vector<std::string> ffmpegArguments(const std::string& ffmpeg, VideoContainer container,
                                         uint32_t width, uint32_t height, const std::string& file) {
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    std::vector<std::string> args = {ffmpeg,      "-hide_banner", "-nostats",
                                     "-loglevel", "error",        "-xerror"};
    args.insert(args.end(), {"-f", "rawvideo", "-pixel_format", "rgba", "-video_size", size,
                             "-framerate", "60", "-i", "pipe:0"});
    for (std::string& a : codecArguments(container)) args.push_back(std::move(a));
    args.insert(args.end(), {"-f", containerName(container), "-y", file});
    return args;
}

// What ffmpeg said last, quoted after an error.
constexpr size_t kQuotedLines = 3;

}  // namespace

VideoOutput::VideoOutput(const std::string& path, VideoContainer container, uint32_t width,
                         uint32_t height)
    : path_(path) {
    const std::string ffmpeg = findFfmpeg();
    if (ffmpeg.empty())
        throw Error("cannot write \"" + path + "\": a video needs the ffmpeg program, which is " +
                    "not in PATH (Debian package ffmpeg: apt-get install ffmpeg)");
    if (container != VideoContainer::Gif && (width % 2 != 0 || height % 2 != 0))
        throw Error("cannot write \"" + path + "\": " + containerName(container) +
                    " video needs an even width and height, not " + std::to_string(width) + "x" +
                    std::to_string(height));
    try {
        file_ = std::make_unique<files::Output>(files::Output::replacing(path));
    } catch (const std::exception& e) {
        throw Error(e.what());
    }
    ffmpeg_.emplace(ffmpegArguments(ffmpeg, container, width, height, file_->temporary()));
}

VideoOutput::~VideoOutput() {
    ffmpeg_.reset();  // stopped before the temporary is removed
    file_.reset();    // not committed: the temporary is removed
}

void VideoOutput::fail(const std::string& what, int status) {
    const std::string said = ffmpeg_->lastErrorLines(kQuotedLines);
    ffmpeg_.reset();
    file_.reset();
    throw Error("cannot write \"" + path_ + "\": " + what + " (" + waitStatusText(status) + ")" +
                (said.empty() ? "" : "; ffmpeg said: " + said));
}

void VideoOutput::write(std::span<const uint8_t> rgba) {
    if (const int error = ffmpeg_->feed(rgba); error != 0)
        fail(std::string("ffmpeg ended before the video was complete (writing to it: ") +
                 errnoText(error) + ")",
             ffmpeg_->finish());
}

void VideoOutput::finish() {
    const int status = ffmpeg_->finish();
    // At -loglevel error ffmpeg says nothing unless something failed.
    if (status != 0) fail("ffmpeg failed", status);
    if (!ffmpeg_->lastErrorLines(1).empty()) fail("ffmpeg reported an error", status);
    try {
        file_->commit();
    } catch (const std::exception& e) {
        throw Error(e.what());
    }
    file_.reset();
}

}  // namespace crystals
