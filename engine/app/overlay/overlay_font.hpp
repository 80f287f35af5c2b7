// The overlay's font: ImGui's default (ProggyClean, 13 pixels) with a one-pixel drop shadow
// baked into the atlas, so that the text reads over bright clouds and dark sky alike without a
// translucent window background (which lavapipe paid for on every pixel it covered).
#pragma once

#include <cstdint>

#include "render/overlay_frame.hpp"

struct ImFontAtlas;

namespace crystals {

struct OutlinedFont {
    OverlayAtlas atlas;
    AtlasRect runs;  // transparent texels kept for the text runs (app/overlay/overlay_text_runs)
};

// Builds `fonts` with the default font, grows each glyph's quad by a pixel right and down, and
// returns the atlas whose glyphs are white with a black shadow (the white pixel ImGui fills
// rectangles with, and its baked lines, unchanged), with a region of runsWidth x runsHeight
// texels for text runs. Call once, before the first frame.
OutlinedFont buildOutlinedFont(ImFontAtlas& fonts, uint32_t runsWidth, uint32_t runsHeight);

}  // namespace crystals
