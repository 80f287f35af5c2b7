#include "app/video_output.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "cli/frame_pattern.hpp"
#include "core/error.hpp"
#include "files/output.hpp"

extern char** environ;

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
std::vector<std::string> codecArguments(const std::string& ext) {
    if (ext == "mp4")
        return {"-vf",  "vflip", "-c:v",     "libx264", "-preset", "veryfast",
                "-crf", "18",    "-pix_fmt", "yuv420p", "-f",      "mp4"};
    if (ext == "webm")
        return {"-vf",       "vflip", "-c:v",     "libvpx-vp9", "-deadline", "realtime",
                "-cpu-used", "8",     "-row-mt",  "1",          "-crf",      "30",
                "-b:v",      "0",     "-pix_fmt", "yuv420p",    "-f",        "webm"};
    return {"-vf", "vflip,fps=50,split[a][b];[a]trim=end_frame=1,palettegen[p];[b][p]paletteuse",
            "-f", "gif"};
}

std::string statusText(int status) {
    if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
    if (WIFSIGNALED(status))
        return std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
               ::strsignal(WTERMSIG(status)) + ")";
    return "status " + std::to_string(status);
}

int waitForExit(pid_t pid) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) return -1;
    }
    return status;
}

}  // namespace

VideoOutput::VideoOutput(const std::string& path, uint32_t width, uint32_t height) : path_(path) {
    const std::string ext = outputExtension(path);
    const std::string ffmpeg = findFfmpeg();
    if (ffmpeg.empty())
        throw Error("cannot write \"" + path + "\": a video needs the ffmpeg program, which is " +
                    "not in PATH (Debian package ffmpeg: apt-get install ffmpeg)");
    if (ext != "gif" && (width % 2 != 0 || height % 2 != 0))
        throw Error("cannot write \"" + path + "\": " + ext + " video needs an even width and " +
                    "height, not " + std::to_string(width) + "x" + std::to_string(height));
    try {
        file_ = std::make_unique<files::Output>(files::Output::replacing(path));
    } catch (const std::exception& e) {
        throw Error(e.what());
    }

    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        throw Error(std::string("cannot start ffmpeg: pipe2: ") + std::strerror(errno));
    std::vector<std::string> args = {ffmpeg,
                                     "-hide_banner",
                                     "-nostats",
                                     "-loglevel",
                                     "error",
                                     "-f",
                                     "rawvideo",
                                     "-pixel_format",
                                     "rgba",
                                     "-video_size",
                                     std::to_string(width) + "x" + std::to_string(height),
                                     "-framerate",
                                     "60",
                                     "-i",
                                     "pipe:0"};
    for (std::string& a : codecArguments(ext)) args.push_back(std::move(a));
    args.insert(args.end(), {"-y", file_->temporary().string()});
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    // A process group of its own: a Ctrl-C on the terminal reaches crystals, which decides.
    posix_spawnattr_setpgroup(&attributes, 0);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    const int error =
        ::posix_spawn(&ffmpeg_, ffmpeg.c_str(), &actions, &attributes, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    ::close(fds[0]);
    if (error != 0) {
        ::close(fds[1]);
        ffmpeg_ = -1;
        throw Error("cannot start ffmpeg (" + ffmpeg + "): " + std::strerror(error));
    }
    pipe_ = fds[1];
    // A write to an ffmpeg that has ended must fail with EPIPE, not kill crystals.
    ::signal(SIGPIPE, SIG_IGN);
}

VideoOutput::~VideoOutput() {
    stopEncoder();
}

void VideoOutput::stopEncoder() {
    if (pipe_ >= 0) ::close(pipe_);
    pipe_ = -1;
    if (ffmpeg_ > 0) {
        ::kill(ffmpeg_, SIGKILL);
        waitForExit(ffmpeg_);
    }
    ffmpeg_ = -1;
    file_.reset();  // not committed: the temporary is removed
}

void VideoOutput::write(std::span<const uint8_t> rgba) {
    size_t done = 0;
    while (done < rgba.size()) {
        const ssize_t n = ::write(pipe_, rgba.data() + done, rgba.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int error = n < 0 ? errno : EIO;
            ::close(pipe_);
            pipe_ = -1;
            const int status = waitForExit(ffmpeg_);
            ffmpeg_ = -1;
            file_.reset();
            throw Error("cannot write \"" + path_ + "\": ffmpeg ended before the video was " +
                        "complete (" + (status >= 0 ? statusText(status) : "not reaped") +
                        "; writing to it: " + std::strerror(error) + ")");
        }
        done += static_cast<size_t>(n);
    }
}

void VideoOutput::finish() {
    ::close(pipe_);
    pipe_ = -1;
    const int status = waitForExit(ffmpeg_);
    ffmpeg_ = -1;
    if (status != 0) {
        file_.reset();
        throw Error("cannot write \"" + path_ + "\": ffmpeg failed (" + statusText(status) + ")");
    }
    try {
        file_->commit();
    } catch (const std::exception& e) {
        throw Error(e.what());
    }
    file_.reset();
}

}  // namespace crystals
