#include "cli/output_target.hpp"

#include <sys/stat.h>

#include <optional>

#include "cli/usage_error.hpp"
#include "files/descriptor_name.hpp"
#include "files/frame_pattern.hpp"

namespace crystals {
namespace {

std::optional<VideoContainer> containerOf(const std::string& extension) {
    if (extension == "mp4") return VideoContainer::Mp4;
    if (extension == "webm") return VideoContainer::Webm;
    if (extension == "gif") return VideoContainer::Gif;
    return std::nullopt;
}

// A FIFO or a device that exists takes one PNG written in place, whatever its name.
bool isExistingStream(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

OutputTarget patternTarget(const std::string& value, const std::string& option) {
    // One file per frame: none of them can be standard output or a descriptor.
    if (value.starts_with("-") || files::namedDescriptor(files::framePath(value, 0)))
        failExpected(option,
                     "a pattern naming files (- is standard output, for one PNG, not a "
                     "pattern)",
                     value);
    if (files::outputExtension(value) != "png")
        failExpected(option,
                     "a pattern ending in .png (one PNG per frame; a video is one file, named "
                     "without a %d conversion)",
                     value);
    return {OutputKind::PngPattern, value};
}

}  // namespace

OutputTarget parseOutputTarget(std::string_view given, const std::string& option) {
    const std::string text(given);
    if (!files::isValidOutput(text))
        failExpected(option,
                     "a PNG path, or a pattern with exactly one integer conversion such as "
                     "frame-%04d.png (%% for a literal %)",
                     text);
    if (files::isFramePattern(text)) return patternTarget(text, option);
    // Not a pattern: the name with each %% as the one % it stands for, as a pattern's files
    // have it ("f-%%.png" writes f-%.png).
    const std::string value = files::framePath(text, 0);
    if (files::namedDescriptor(value))
        return {value == "-" ? OutputKind::StandardOutput : OutputKind::Descriptor, value};
    const std::string extension = files::outputExtension(value);
    if (extension == "png") return {OutputKind::PngFile, value};
    if (const auto container = containerOf(extension))
        return {OutputKind::Video, value, *container};
    if (isExistingStream(value)) return {OutputKind::PngFile, value};
    failExpected(option,
                 "a name ending in .png (one PNG), .mp4, .webm or .gif (a video), in any case; "
                 "- for standard output; or an existing FIFO or device",
                 text);
}

const char* containerName(VideoContainer container) {
    switch (container) {
        case VideoContainer::Mp4:
            return "mp4";
        case VideoContainer::Webm:
            return "webm";
        case VideoContainer::Gif:
            return "gif";
    }
    return "mp4";
}

}  // namespace crystals
