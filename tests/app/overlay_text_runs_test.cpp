// The overlay's text runs (app/overlay/overlay_text_runs): text drawn as one quad per run must put
// the same pixels on screen as ImGui's quad per glyph. Both are drawn here by a reference that
// samples the atlas as the overlay's pipeline does (nearest texel, tinted, "over").
#include <gtest/gtest.h>

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/overlay/overlay_font.hpp"
#include "app/overlay/overlay_text_runs.hpp"

namespace crystals {
namespace {

constexpr int kWidth = 420, kHeight = 260;

// One draw list's vertices and indices, and its commands' ranges.
struct ListCopy {
    std::vector<ImDrawVert> vertices;
    std::vector<ImDrawIdx> indices;
    std::vector<ImDrawCmd> commands;
};

std::vector<ListCopy> copyOf(const ImDrawData& data) {
    std::vector<ListCopy> out;
    for (int n = 0; n < data.CmdListsCount; ++n) {
        const ImDrawList& l = *data.CmdLists[n];
        out.push_back({{l.VtxBuffer.begin(), l.VtxBuffer.end()},
                       {l.IdxBuffer.begin(), l.IdxBuffer.end()},
                       {l.CmdBuffer.begin(), l.CmdBuffer.end()}});
    }
    return out;
}

size_t indexCount(const std::vector<ListCopy>& lists) {
    size_t n = 0;
    for (const ListCopy& l : lists)
        for (const ImDrawCmd& c : l.commands) n += c.ElemCount;
    return n;
}

// Straight-alpha RGBA in [0, 1], rows from the top.
using Canvas = std::vector<float>;

// Draws every triangle pair that is an axis-aligned textured quad (all the text there is).
Canvas draw(const std::vector<ListCopy>& lists, const OverlayAtlas& atlas) {
    Canvas canvas(size_t(kWidth) * kHeight * 4, 0.0f);
    for (const ListCopy& l : lists)
        for (const ImDrawCmd& c : l.commands)
            for (unsigned i = c.IdxOffset; i + 6 <= c.IdxOffset + c.ElemCount; i += 6) {
                const ImDrawVert& a = l.vertices[c.VtxOffset + l.indices[i]];
                const ImDrawVert& b = l.vertices[c.VtxOffset + l.indices[i + 2]];
                const float tint[4] = {float(a.col & 255) / 255, float((a.col >> 8) & 255) / 255,
                                       float((a.col >> 16) & 255) / 255, float(a.col >> 24) / 255};
                for (int y = std::max(0, int(std::floor(a.pos.y)));
                     y < std::min(kHeight, int(std::ceil(b.pos.y))); ++y)
                    for (int x = std::max(0, int(std::floor(a.pos.x)));
                         x < std::min(kWidth, int(std::ceil(b.pos.x))); ++x) {
                        const float px = float(x) + 0.5f, py = float(y) + 0.5f;
                        if (px < a.pos.x || px >= b.pos.x || py < a.pos.y || py >= b.pos.y)
                            continue;
                        const float u =
                            a.uv.x + (px - a.pos.x) / (b.pos.x - a.pos.x) * (b.uv.x - a.uv.x);
                        const float v =
                            a.uv.y + (py - a.pos.y) / (b.pos.y - a.pos.y) * (b.uv.y - a.uv.y);
                        const int tx =
                            std::clamp(int(u * float(atlas.width)), 0, int(atlas.width) - 1);
                        const int ty =
                            std::clamp(int(v * float(atlas.height)), 0, int(atlas.height) - 1);
                        const uint8_t* texel = &atlas.rgba[(size_t(ty) * atlas.width + tx) * 4];
                        float src[4];
                        for (int k = 0; k < 4; ++k) src[k] = tint[k] * float(texel[k]) / 255;
                        float* dst = &canvas[(size_t(y) * kWidth + x) * 4];
                        const float alpha = src[3] + dst[3] * (1 - src[3]);
                        for (int k = 0; k < 3; ++k)
                            dst[k] =
                                alpha > 0
                                    ? (src[k] * src[3] + dst[k] * dst[3] * (1 - src[3])) / alpha
                                    : 0;
                        dst[3] = alpha;
                    }
            }
    return canvas;
}

float largestDifference(const Canvas& a, const Canvas& b) {
    float most = 0;
    for (size_t i = 0; i < a.size(); i += 4) {
        // Colour only counts where the pixel is not transparent.
        most = std::max(most, std::abs(a[i + 3] - b[i + 3]));
        if (a[i + 3] > 0 || b[i + 3] > 0)
            for (int k = 0; k < 3; ++k) most = std::max(most, std::abs(a[i + k] - b[i + k]));
    }
    return most;
}

void applyUpdates(const std::vector<OverlayAtlasUpdate>& updates, OverlayAtlas& atlas) {
    for (const OverlayAtlasUpdate& u : updates)
        for (uint32_t y = 0; y < u.where.height; ++y)
            std::copy_n(&u.rgba[size_t(y) * u.where.width * 4], size_t(u.where.width) * 4,
                        &atlas.rgba[(size_t(u.where.y + y) * atlas.width + u.where.x) * 4]);
}

class TextRuns : public ::testing::Test {
  protected:
    TextRuns() : context_(ImGui::CreateContext()) {
        ImGui::GetIO().IniFilename = nullptr;
        font_ = buildOutlinedFont(*ImGui::GetIO().Fonts, 1016, 64);
        atlas_ = font_.atlas;
        runs_.emplace(*ImGui::GetIO().Fonts->Fonts[0], font_.atlas, font_.runs);
    }
    ~TextRuns() override { ImGui::DestroyContext(context_); }

    // One frame of `body` inside a fixed window without background or decoration.
    ImDrawData& frame(const std::function<void()>& body, float scale = 1.0f) {
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = {float(kWidth), float(kHeight)};
        io.DeltaTime = 1.0f / 60;
        io.FontGlobalScale = scale;
        ImGui::NewFrame();
        ImGui::SetNextWindowPos({3, 2});
        ImGui::SetNextWindowSize({float(kWidth) - 6, float(kHeight) - 4});
        ImGui::Begin("text", nullptr,
                     ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground);
        body();
        ImGui::End();
        ImGui::Render();
        return *ImGui::GetDrawData();
    }

    // Merges `data`: the picture must be that of its glyph quads. Returns the updates.
    std::vector<OverlayAtlasUpdate> mergeAndCompare(ImDrawData& data, size_t* before = nullptr,
                                                    size_t* after = nullptr) {
        const std::vector<ListCopy> glyphs = copyOf(data);
        const Canvas expected = draw(glyphs, atlas_);
        std::vector<OverlayAtlasUpdate> updates;
        runs_->merge(data, updates);
        for (const OverlayAtlasUpdate& update : updates) {
            const AtlasRect& u = update.where;
            EXPECT_GE(u.x, font_.runs.x);
            EXPECT_GE(u.y, font_.runs.y);
            EXPECT_LE(u.x + u.width, font_.runs.x + font_.runs.width);
            EXPECT_LE(u.y + u.height, font_.runs.y + font_.runs.height);
        }
        applyUpdates(updates, atlas_);
        const std::vector<ListCopy> merged = copyOf(data);
        EXPECT_LE(largestDifference(expected, draw(merged, atlas_)), 1.5f / 255);
        int total = 0;
        for (const ListCopy& l : merged) total += int(l.indices.size());
        EXPECT_EQ(data.TotalIdxCount, total);
        if (before) *before = indexCount(glyphs);
        if (after) *after = indexCount(merged);
        return updates;
    }

    ImGuiContext* context_;
    OutlinedFont font_;
    OverlayAtlas atlas_;  // the font's, with the updates applied
    std::optional<OverlayTextRuns> runs_;
};

void matrixLike() {
    ImGui::TextUnformatted("emerald: translation along +Y");
    ImGui::Text("height = %.3f", 0.7);
    const float rows[2][4] = {{1.0f, 0.0f, -0.588f, 12.5f}, {0.809f, 1.0f, 0.0f, -1.0f}};
    for (const auto& row : rows)
        for (int c = 0; c < 4; ++c) {
            if (c) ImGui::SameLine();
            if (c == 2)
                ImGui::TextColored({1.0f, 0.85f, 0.25f, 1.0f}, "%6.3f", row[c]);
            else
                ImGui::Text("%6.3f", row[c]);
        }
    ImGui::TextDisabled("disabled: half transparent");
    ImGui::TextWrapped("a device name long enough to wrap onto a second line of the window");
}

TEST(OverlayTextRunsSetup, TheRegionMustLieInsideTheAtlas) {
    ImGuiContext* context = ImGui::CreateContext();
    const OutlinedFont font = buildOutlinedFont(*ImGui::GetIO().Fonts, 512, 32);
    AtlasRect outside = font.runs;
    outside.y = font.atlas.height - 8;
    try {
        OverlayTextRuns runs(*ImGui::GetIO().Fonts->Fonts[0], font.atlas, outside);
        ADD_FAILURE() << "a region outside the atlas was accepted";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("is not inside the"), std::string::npos) << e.what();
    }
    ImGui::DestroyContext(context);
}

TEST_F(TextRuns, RunsDrawTheGlyphsPixelsWithAThirdOfTheIndices) {
    size_t before = 0, after = 0;
    const auto updates = mergeAndCompare(frame(matrixLike), &before, &after);
    EXPECT_FALSE(updates.empty());
    EXPECT_LT(after * 3, before) << before << " indices became " << after;
}

TEST_F(TextRuns, AtTwiceTheScaleToo) {
    size_t before = 0, after = 0;
    mergeAndCompare(frame(matrixLike, 2.0f), &before, &after);
    EXPECT_LT(after * 3, before) << before << " indices became " << after;
}

TEST_F(TextRuns, ARunIsComposedOnceThenDrawnAgainFromTheAtlas) {
    mergeAndCompare(frame(matrixLike));
    const size_t cached = runs_->cachedRuns();
    EXPECT_GT(cached, 0u);
    EXPECT_TRUE(mergeAndCompare(frame(matrixLike)).empty());
    EXPECT_EQ(runs_->cachedRuns(), cached);
}

// A single glyph gains nothing from a run, and glyphs further apart than a space are two runs
// (the blank between them would cost as much as the glyphs).
TEST_F(TextRuns, SingleGlyphsAndWideGapsAreNotMerged) {
    size_t before = 0, after = 0;
    mergeAndCompare(frame([] { ImGui::TextUnformatted("x"); }), &before, &after);
    EXPECT_EQ(after, before);
    mergeAndCompare(frame([] { ImGui::TextUnformatted("ab      cd"); }), &before, &after);
    EXPECT_EQ(before, 4u * 6);
    EXPECT_EQ(after, 2u * 6);
}

// New text every frame fills the region: it starts again and every frame still draws right.
TEST_F(TextRuns, AFullRegionStartsAgain) {
    size_t most = 0;
    for (int k = 0; k < 120; ++k) {
        mergeAndCompare(frame([k] {
            for (int line = 0; line < 8; ++line)
                ImGui::Text("frame %d, line %d: %.4f", k, line, k * 0.37 + line);
        }));
        most = std::max(most, runs_->cachedRuns());
    }
    // 64 texel rows hold four rows of runs (what does not fit stays glyph quads), and the
    // region starts again once half full.
    EXPECT_LT(most, 8u * 8);
}

}  // namespace
}  // namespace crystals
