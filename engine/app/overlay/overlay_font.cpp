#include "app/overlay/overlay_font.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>
#include <utility>

#include <imgui.h>

#include "core/error.hpp"

namespace crystals {
namespace {

constexpr int kShadow = 1;  // pixels right and down of the ink

// A glyph's texels in the atlas: [x0, x1) x [y0, y1).
struct TexelRect {
    int x0, y0, x1, y1;
};

TexelRect texelsOf(const ImFontGlyph& g, int width, int height) {
    return {int(std::lround(g.U0 * width)), int(std::lround(g.V0 * height)),
            int(std::lround(g.U1 * width)), int(std::lround(g.V1 * height))};
}

// Writes the glyph over `rect` grown by kShadow to the right and down: white ink, black where
// ink lies up or left within kShadow (a drop shadow), transparent elsewhere.
void shadowGlyph(const unsigned char* alpha, int width, TexelRect r, OverlayAtlas& out) {
    const auto ink = [&](int x, int y) {
        return x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1 ? alpha[y * width + x] : 0;
    };
    for (int y = r.y0; y < r.y1 + kShadow; ++y)
        for (int x = r.x0; x < r.x1 + kShadow; ++x) {
            int rim = 0;
            for (int dy = 0; dy <= kShadow; ++dy)
                for (int dx = 0; dx <= kShadow; ++dx) rim = std::max(rim, ink(x - dx, y - dy));
            const int a = ink(x, y);
            uint8_t* texel = &out.rgba[(size_t(y) * out.width + size_t(x)) * 4];
            texel[0] = texel[1] = texel[2] = uint8_t(a);
            texel[3] = uint8_t(std::max(a, rim));
        }
}

}  // namespace

OutlinedFont buildOutlinedFont(ImFontAtlas& fonts, uint32_t runsWidth, uint32_t runsHeight) {
    // Room for the shadow between glyphs, and a texel more.
    fonts.TexGlyphPadding = kShadow + 1;
    // Wide enough for the runs' region beside its padding; no taller than the glyphs and it.
    fonts.TexDesiredWidth = int(std::bit_ceil(runsWidth + 2 * uint32_t(fonts.TexGlyphPadding)));
    fonts.Flags |= ImFontAtlasFlags_NoPowerOfTwoHeight;
    ImFont* font = fonts.AddFontDefault();
    const int runs = fonts.AddCustomRectRegular(int(runsWidth), int(runsHeight));
    unsigned char* alpha = nullptr;
    int width = 0, height = 0;
    fonts.GetTexDataAsAlpha8(&alpha, &width, &height);
    if (!font || !alpha || width <= 0 || height <= 0)
        throw Error("overlay font: ImGui built no font atlas");
    const ImFontAtlasCustomRect* region = fonts.GetCustomRectByIndex(runs);
    if (!region || !region->IsPacked())
        throw Error("overlay font: ImGui found no room for the " + std::to_string(runsWidth) + "x" +
                    std::to_string(runsHeight) + " text runs in its atlas");

    OverlayAtlas atlas{uint32_t(width), uint32_t(height), {}};
    atlas.rgba.resize(size_t(width) * size_t(height) * 4);
    for (size_t i = 0; i < size_t(width) * size_t(height); ++i) {
        uint8_t* texel = &atlas.rgba[i * 4];
        texel[0] = texel[1] = texel[2] = 255;
        texel[3] = alpha[i];
    }
    const float du = float(kShadow) / float(width), dv = float(kShadow) / float(height);
    for (ImFontGlyph& g : font->Glyphs) {
        if (!g.Visible) continue;
        const TexelRect r = texelsOf(g, width, height);
        if (r.x1 + kShadow > width || r.y1 + kShadow > height)
            throw Error(
                "overlay font: a glyph lies on the atlas's edge, with no room for its shadow");
        shadowGlyph(alpha, width, r, atlas);
        // The quad and its texture coordinates grow alike (the default font is not
        // oversampled: a glyph pixel is a texel).
        g.X1 += kShadow, g.Y1 += kShadow;
        g.U1 += du, g.V1 += dv;
    }
    return {std::move(atlas), {region->X, region->Y, runsWidth, runsHeight}};
}

}  // namespace crystals
