// The overlay's font: ImGui's default (ProggyClean, 13 pixels) with a one-pixel drop shadow
// baked into the atlas, so that the text reads over bright clouds and dark sky alike without a
// translucent window background (which lavapipe paid for on every pixel it covered).
#pragma once

#include "render/overlay_pass.hpp"

struct ImFontAtlas;

namespace crystals {

// Builds `fonts` with the default font, grows each glyph's quad by a pixel right and down, and
// returns the atlas whose glyphs are white with a black shadow (the white pixel ImGui fills
// rectangles with, and its baked lines, unchanged). Call once, before the first frame.
OverlayAtlas buildOutlinedFont(ImFontAtlas& fonts);

}  // namespace crystals
