// --out, parsed once: what a run writes and where. Every user (the rules between options, the
// headless outputs, the window's --out) switches on the kind instead of reading the text again.
#pragma once

#include <string>
#include <string_view>

namespace crystals {

enum class OutputKind {
    PngFile,         // one PNG, the last frame: a new or regular file replaced atomically, or
                     // an existing FIFO or device written in place
    PngPattern,      // one PNG per frame, named by a printf-style pattern (frame-%04d.png)
    Video,           // one video encoded by ffmpeg, in `container`
    StandardOutput,  // "-": one PNG on standard output
    Descriptor,      // /dev/stdout, /dev/fd/N, /proc/self/fd/N: one PNG through that descriptor
};

enum class VideoContainer { Mp4, Webm, Gif };

struct OutputTarget {
    OutputKind kind = OutputKind::PngFile;
    // The pattern as given; the file, video or descriptor name with each %% as its one %.
    std::string path = "crystals.png";
    VideoContainer container = VideoContainer::Mp4;  // Video only

    // One PNG, the last frame (a file, standard output or a descriptor).
    bool onePng() const {
        return kind == OutputKind::PngFile || kind == OutputKind::StandardOutput ||
               kind == OutputKind::Descriptor;
    }
};

// The target `value` names; throws UsageError naming `option`, what was given and what is
// expected. Extensions are matched in any case (.PNG, .Mp4).
OutputTarget parseOutputTarget(std::string_view value, const std::string& option);
// "mp4", "webm", "gif": ffmpeg's name of the container (-f) and the extension.
const char* containerName(VideoContainer container);

}  // namespace crystals
