// The names of the files a run writes: a video (.mp4, .webm, .gif), one PNG path, or a
// printf-style pattern with one integer conversion (%d, %04u, %-5i ...) that numbers every
// frame; %% is a literal %. Beside files::Output, which writes them: the command line checks an
// --out with it, the headless outputs name each frame's file with it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace files {

// True for a non-empty name with at most one integer conversion and no other % use.
bool isValidOutput(std::string_view out);
// True when `out` holds one printf-style frame-number conversion such as %04d.
bool isFramePattern(const std::string& out);
// The file name for frame `frame` (the pattern expanded as printf would, or `out` itself).
std::string framePath(const std::string& out, uint32_t frame);
// The extension of the last path component, in lower case ("" when there is none).
std::string outputExtension(const std::string& out);
// True for a name ending in .mp4, .webm or .gif (any case).
bool isVideoPath(const std::string& out);

}  // namespace files
