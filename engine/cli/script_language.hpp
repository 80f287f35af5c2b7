// The --script language: the window's test input by frame, "F@10,size=640x360@20,Escape@41".
// Each item is ACTION@FRAME; the window plays the steps back (app/input/script_playback.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace crystals {

// One step of a window test script: what happens before frame `frame` is drawn.
struct ScriptStep {
    enum class Kind {
        Tap,      // key pressed and released
        Press,    // key held down ("+KEY")
        Release,  // key let go ("-KEY")
        Size,     // window resized to x by y ("size=WxH")
        Drag,     // left-button drag by x, y window units ("drag=DX:DY")
        Iconify,  // minimised
        Restore,  // restored from minimised
        Close,    // the window's close button
    };
    Kind kind;
    std::string key;  // Tap, Press, Release: a name from scriptKeyNames()
    int x = 0, y = 0;
    uint32_t frame = 0;
};

// The steps of `value`, in frame order (stable). Throws UsageError naming `option`.
std::vector<ScriptStep> parseScript(std::string_view value, const std::string& option);

}  // namespace crystals
