// Text drawn as one quad per run of glyphs. ImGui draws a quad per glyph, and lavapipe pays per
// triangle and per 4x4 block each triangle touches: the panel's ~700 glyph quads were most of
// the overlay's cost. After each build, glyph quads that follow one another in the draw order
// on one line, in one colour and at most a space apart, become one quad textured from a region
// of the font atlas where that run is composed once from its glyphs' texels. A run is kept
// while the region has room and drawn again from there; when the region is half full at the
// start of a frame it is emptied, so a frame's runs always fit.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "render/overlay_frame.hpp"

struct ImDrawData;
struct ImDrawList;
struct ImFont;

namespace crystals {

class OverlayTextRuns {
  public:
    // `font`'s glyphs lie in `atlas` (after buildOutlinedFont); `region` is the part of the
    // atlas kept for runs (transparent at first).
    OverlayTextRuns(const ImFont& font, const OverlayAtlas& atlas, AtlasRect region);

    // Rewrites `data`'s lists in place (fewer indices, the first glyph's vertices of each
    // run moved to the run's quad) and appends the texels of the runs first composed now.
    void merge(ImDrawData& data, std::vector<OverlayAtlasUpdate>& updates);

    size_t cachedRuns() const { return placed_.size(); }

  private:
    struct Glyph {
        float u0, v0, u1, v1;  // as in the draw list's vertices
        int texelX, texelY;    // its texels' top left in the atlas
        int width, height;     // texels, equal to its quad at scale 1
        int offsetX, offsetY;  // the quad's top left from the pen, at scale 1
        float advance;
        unsigned codepoint;
    };
    struct GlyphQuad;  // one glyph found in a draw list
    struct Run;
    struct RunExtent {  // texels from the first glyph's pen and the line's top
        int left, top, right, bottom;
    };
    void mergeList(ImDrawList& list, std::vector<OverlayAtlasUpdate>& updates);
    bool findGlyph(const ImDrawList& list, unsigned vtxOffset, unsigned idx, GlyphQuad& out) const;
    // `q` goes on at the end of `run`; then `pen` is its pen from the first glyph's, texels.
    bool continues(const Run& run, const GlyphQuad& q, int& pen) const;
    // The run's place in the region, composing it there when new; false when it is full.
    bool place(const Run& run, const RunExtent& extent, AtlasRect& where,
               std::vector<OverlayAtlasUpdate>& updates);

    std::vector<uint8_t> texels_;  // the atlas's, where the glyphs are read from
    uint32_t atlasWidth_, atlasHeight_;
    AtlasRect region_;
    std::unordered_map<uint64_t, Glyph> glyphs_;  // by the bits of (u0, v0)
    float spaceAdvance_ = 0.0f;
    int lineHeight_ = 0;  // the glyphs' extent from a line's top, at scale 1: a shelf's height
    std::unordered_map<std::string, AtlasRect> placed_;
    uint32_t shelfX_ = 0, shelfY_ = 0;  // where the next run goes
};

}  // namespace crystals
