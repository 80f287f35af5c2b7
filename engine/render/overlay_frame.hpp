// What the overlay hands the renderer each frame: ImGui's draw lists, and the texels it
// changed in its atlas (the text runs composed for that frame, app/overlay/overlay_text_runs).
#pragma once

#include <cstdint>
#include <vector>

struct ImDrawData;

namespace crystals {

// The font atlas as the overlay built it: RGBA texels, rows from the top.
struct OverlayAtlas {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

struct AtlasRect {
    uint32_t x = 0, y = 0, width = 0, height = 0;
};

// New RGBA texels for a rectangle of the atlas, rows from the top.
struct OverlayAtlasUpdate {
    AtlasRect where;
    std::vector<uint8_t> rgba;
};

struct OverlayFrame {
    const ImDrawData* lists = nullptr;
    std::vector<OverlayAtlasUpdate> atlasUpdates;  // to copy before `lists` are drawn
};

}  // namespace crystals
