#include "app/overlay/overlay_text_runs.hpp"

#include <algorithm>
#include <bit>
#include <climits>
#include <cmath>
#include <cstring>

#include <imgui.h>

#include "core/error.hpp"

namespace crystals {
namespace {

constexpr uint32_t kGap = 1;  // transparent texels between runs in the region

uint64_t uvKey(float u, float v) {
    return (uint64_t(std::bit_cast<uint32_t>(u)) << 32) | std::bit_cast<uint32_t>(v);
}

bool whole(float v, int& out) {
    out = int(std::lround(v));
    return std::abs(v - float(out)) < 1e-3f;
}

bool near(float a, float b, float tolerance) {
    return std::abs(a - b) <= tolerance;
}

// `src` over `dst`, straight alpha, as the overlay's pipeline blends one glyph over another.
void over(uint8_t* dst, const uint8_t* src) {
    const unsigned sa = src[3], da = dst[3];
    if (sa == 0) return;
    if (sa == 255 || da == 0) {
        std::memcpy(dst, src, 4);
        return;
    }
    const unsigned below = da * (255 - sa);  // the weight of dst, times 255
    const unsigned a = sa * 255 + below;     // the result's alpha, times 255
    for (int c = 0; c < 3; ++c) dst[c] = uint8_t((src[c] * sa * 255 + dst[c] * below + a / 2) / a);
    dst[3] = uint8_t((a + 127) / 255);
}

}  // namespace

struct OverlayTextRuns::GlyphQuad {
    const Glyph* glyph;
    unsigned vertex;  // the first of its four vertices, relative to the command's VtxOffset
    ImU32 color;
    float scale;          // screen pixels per texel
    float penX, lineTop;  // screen pixels
};

struct OverlayTextRuns::Run {
    std::vector<GlyphQuad> quads;
    std::vector<int> pens;  // each glyph's pen from the first's, in texels
};

OverlayTextRuns::OverlayTextRuns(const ImFont& font, const OverlayAtlas& atlas, AtlasRect region)
    : texels_(atlas.rgba), atlasWidth_(atlas.width), atlasHeight_(atlas.height), region_(region) {
    if (region.width == 0 || region.height == 0 || region.x + region.width > atlas.width ||
        region.y + region.height > atlas.height)
        throw Error("overlay text runs: the region " + std::to_string(region.width) + "x" +
                    std::to_string(region.height) + " at " + std::to_string(region.x) + "," +
                    std::to_string(region.y) + " is not inside the " + std::to_string(atlas.width) +
                    "x" + std::to_string(atlas.height) + " atlas");
    int top = INT_MAX, bottom = INT_MIN;  // over every glyph
    for (const ImFontGlyph& g : font.Glyphs) {
        if (!g.Visible) continue;
        Glyph out{};
        out.u0 = g.U0, out.v0 = g.V0, out.u1 = g.U1, out.v1 = g.V1;
        out.texelX = int(std::lround(g.U0 * float(atlas.width)));
        out.texelY = int(std::lround(g.V0 * float(atlas.height)));
        out.width = int(std::lround(g.U1 * float(atlas.width))) - out.texelX;
        out.height = int(std::lround(g.V1 * float(atlas.height))) - out.texelY;
        int x1 = 0, y1 = 0;
        // Only glyphs whose quad is their texels at scale 1 (so the default font's): a run is
        // then its glyphs' texels side by side. Any other glyph stays a quad of its own.
        if (!whole(g.X0, out.offsetX) || !whole(g.Y0, out.offsetY) || !whole(g.X1, x1) ||
            !whole(g.Y1, y1) || out.width <= 0 || out.height <= 0 ||
            x1 - out.offsetX != out.width || y1 - out.offsetY != out.height)
            continue;
        out.advance = g.AdvanceX;
        out.codepoint = g.Codepoint;
        glyphs_.emplace(uvKey(g.U0, g.V0), out);
        top = std::min(top, out.offsetY);
        bottom = std::max(bottom, y1);
    }
    if (const ImFontGlyph* space = font.FindGlyphNoFallback(' ')) spaceAdvance_ = space->AdvanceX;
    lineHeight_ = glyphs_.empty() ? 0 : bottom - top;
}

void OverlayTextRuns::merge(ImDrawData& data, std::vector<OverlayAtlasUpdate>& updates) {
    // Half full: start again, so that the whole of this frame's text has the other half.
    if (shelfY_ * 2 > region_.height) {
        placed_.clear();
        shelfX_ = shelfY_ = 0;
    }
    data.TotalIdxCount = 0;
    for (int n = 0; n < data.CmdListsCount; ++n) {
        mergeList(*data.CmdLists[n], updates);
        data.TotalIdxCount += data.CmdLists[n]->IdxBuffer.Size;
    }
}

// ImGui's glyph quad, as ImFont::RenderText writes it: four vertices (top left, top right,
// bottom right, bottom left) with the glyph's texture coordinates, indices 0 1 2 0 2 3.
bool OverlayTextRuns::findGlyph(const ImDrawList& list, unsigned vtxOffset, unsigned i,
                                GlyphQuad& q) const {
    const ImDrawIdx* idx = list.IdxBuffer.Data + i;
    const unsigned a = idx[0];
    if (idx[1] != a + 1 || idx[2] != a + 2 || idx[3] != a || idx[4] != a + 2 || idx[5] != a + 3)
        return false;
    if (vtxOffset + a + 4 > unsigned(list.VtxBuffer.Size)) return false;
    const ImDrawVert* v = list.VtxBuffer.Data + vtxOffset + a;
    const auto found = glyphs_.find(uvKey(v[0].uv.x, v[0].uv.y));
    if (found == glyphs_.end()) return false;
    const Glyph& g = found->second;
    // The whole glyph: ImGui's clipping of text to a frame moves coordinates, and such a
    // glyph stays as it is.
    if (v[2].uv.x != g.u1 || v[2].uv.y != g.v1 || v[1].uv.x != g.u1 || v[1].uv.y != g.v0 ||
        v[3].uv.x != g.u0 || v[3].uv.y != g.v1)
        return false;
    if (v[1].pos.x != v[2].pos.x || v[1].pos.y != v[0].pos.y || v[3].pos.x != v[0].pos.x ||
        v[3].pos.y != v[2].pos.y)
        return false;
    if (v[1].col != v[0].col || v[2].col != v[0].col || v[3].col != v[0].col) return false;
    const float scale = (v[2].pos.x - v[0].pos.x) / float(g.width);
    if (!(scale > 0.0f) ||
        !near(v[2].pos.y - v[0].pos.y, scale * float(g.height), 1e-3f * scale * float(g.height)))
        return false;
    q = {&g,
         a,
         v[0].col,
         scale,
         v[0].pos.x - scale * float(g.offsetX),
         v[0].pos.y - scale * float(g.offsetY)};
    return true;
}

// `q` goes on at the end of `run`: the same colour, size and line, its pen where the last
// glyph's advance (and at most one space) put it, a whole number of texels from the first.
bool OverlayTextRuns::continues(const Run& run, const GlyphQuad& q, int& pen) const {
    const GlyphQuad& first = run.quads.front();
    const GlyphQuad& last = run.quads.back();
    if (q.color != first.color || !near(q.scale, first.scale, 1e-4f * first.scale) ||
        !near(q.lineTop, first.lineTop, 1e-3f))
        return false;
    const float gap = q.penX - (last.penX + last.glyph->advance * last.scale);
    if (gap < -1e-3f || gap > (spaceAdvance_ + 1e-3f) * q.scale) return false;
    return whole((q.penX - first.penX) / first.scale, pen) &&
           uint32_t(pen + q.glyph->offsetX + q.glyph->width) <= region_.width;
}

bool OverlayTextRuns::place(const Run& run, const RunExtent& extent, AtlasRect& where,
                            std::vector<OverlayAtlasUpdate>& updates) {
    std::string key;
    key.reserve(run.quads.size() * 2 * sizeof(int));
    for (size_t i = 0; i < run.quads.size(); ++i) {
        const unsigned codepoint = run.quads[i].glyph->codepoint;
        const int pen = run.pens[i];
        key.append(reinterpret_cast<const char*>(&codepoint), sizeof codepoint);
        key.append(reinterpret_cast<const char*>(&pen), sizeof pen);
    }
    if (const auto found = placed_.find(key); found != placed_.end()) {
        where = found->second;
        return true;
    }
    const uint32_t width = uint32_t(extent.right - extent.left);
    const uint32_t height = uint32_t(extent.bottom - extent.top);
    if (width > region_.width) return false;
    if (shelfX_ + width > region_.width) {
        shelfX_ = 0;
        shelfY_ += uint32_t(lineHeight_) + kGap;
    }
    if (shelfY_ + height > region_.height) return false;
    where = {region_.x + shelfX_, region_.y + shelfY_, width, height};
    shelfX_ += width + kGap;

    OverlayAtlasUpdate update{where, std::vector<uint8_t>(size_t(width) * height * 4, 0)};
    for (size_t i = 0; i < run.quads.size(); ++i) {
        const Glyph& g = *run.quads[i].glyph;
        const int dx = run.pens[i] + g.offsetX - extent.left, dy = g.offsetY - extent.top;
        for (int y = 0; y < g.height; ++y)
            for (int x = 0; x < g.width; ++x)
                over(&update.rgba[(size_t(dy + y) * width + size_t(dx + x)) * 4],
                     &texels_[(size_t(g.texelY + y) * atlasWidth_ + size_t(g.texelX + x)) * 4]);
    }
    placed_.emplace(std::move(key), where);
    updates.push_back(std::move(update));
    return true;
}

void OverlayTextRuns::mergeList(ImDrawList& list, std::vector<OverlayAtlasUpdate>& updates) {
    ImVector<ImDrawIdx> out;
    out.reserve(list.IdxBuffer.Size);
    const auto quadIndices = [&](unsigned a) {
        for (unsigned k : {0u, 1u, 2u, 0u, 2u, 3u}) out.push_back(ImDrawIdx(a + k));
    };
    for (ImDrawCmd& cmd : list.CmdBuffer) {
        const unsigned begin = cmd.IdxOffset, end = begin + cmd.ElemCount;
        const unsigned first = unsigned(out.Size);
        Run run;
        // The run so far as one quad where it has two glyphs or more, else as it was.
        const auto flush = [&] {
            if (run.quads.empty()) return;
            RunExtent extent{INT_MAX, INT_MAX, INT_MIN, INT_MIN};
            for (size_t i = 0; i < run.quads.size(); ++i) {
                const Glyph& g = *run.quads[i].glyph;
                extent.left = std::min(extent.left, run.pens[i] + g.offsetX);
                extent.right = std::max(extent.right, run.pens[i] + g.offsetX + g.width);
                extent.top = std::min(extent.top, g.offsetY);
                extent.bottom = std::max(extent.bottom, g.offsetY + g.height);
            }
            AtlasRect where;
            if (run.quads.size() >= 2 && place(run, extent, where, updates)) {
                const GlyphQuad& q = run.quads.front();
                ImDrawVert* v = list.VtxBuffer.Data + cmd.VtxOffset + q.vertex;
                const float x0 = q.penX + q.scale * float(extent.left);
                const float y0 = q.lineTop + q.scale * float(extent.top);
                const float x1 = x0 + q.scale * float(where.width);
                const float y1 = y0 + q.scale * float(where.height);
                const float u0 = float(where.x) / float(atlasWidth_);
                const float v0 = float(where.y) / float(atlasHeight_);
                const float u1 = float(where.x + where.width) / float(atlasWidth_);
                const float v1 = float(where.y + where.height) / float(atlasHeight_);
                v[0].pos = {x0, y0}, v[0].uv = {u0, v0};
                v[1].pos = {x1, y0}, v[1].uv = {u1, v0};
                v[2].pos = {x1, y1}, v[2].uv = {u1, v1};
                v[3].pos = {x0, y1}, v[3].uv = {u0, v1};
                quadIndices(q.vertex);
            } else {
                for (const GlyphQuad& q : run.quads) quadIndices(q.vertex);
            }
            run.quads.clear();
            run.pens.clear();
        };
        unsigned i = begin;
        while (i < end) {
            GlyphQuad q;
            if (i + 6 <= end && findGlyph(list, cmd.VtxOffset, i, q)) {
                int pen = 0;
                if (!run.quads.empty() && !continues(run, q, pen)) {
                    flush();
                    pen = 0;
                }
                run.quads.push_back(q);
                run.pens.push_back(pen);
                i += 6;
            } else {
                flush();
                const unsigned n = std::min(3u, end - i);
                for (unsigned k = 0; k < n; ++k) out.push_back(list.IdxBuffer[int(i + k)]);
                i += n;
            }
        }
        flush();
        cmd.IdxOffset = first;
        cmd.ElemCount = unsigned(out.Size) - first;
    }
    list.IdxBuffer.swap(out);
}

}  // namespace crystals
