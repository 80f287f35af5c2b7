// The overlay's frame-time plot (app/overlay/overlay_plot) in ImGui's draw data, without a GPU: a
// steady line (the fixed clock's 16.7 ms) lies well inside the plot, never along a border,
// and grows from the right edge as the history fills; its value is written beside it.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "app/overlay/overlay_plot.hpp"

namespace crystals {
namespace {

struct Box {
    float left = 1e9f, top = 1e9f, right = -1e9f, bottom = -1e9f;
    void add(ImVec2 p) {
        left = std::min(left, p.x), right = std::max(right, p.x);
        top = std::min(top, p.y), bottom = std::max(bottom, p.y);
    }
};

class Plot : public ::testing::Test {
  protected:
    Plot() : context_(ImGui::CreateContext()) {
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        unsigned char* pixels;
        int w, h;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    }
    ~Plot() override { ImGui::DestroyContext(context_); }

    // The plot of `ms` in a window: the bounds of its outline and of its line, and how many
    // the vertices of text (the title above it, the value inside).
    void draw(const std::vector<float>& ms) {
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = {400, 200};
        io.DeltaTime = 1.0f / 60;
        ImGui::NewFrame();
        ImGui::SetNextWindowPos({10, 10});
        ImGui::SetNextWindowSize({300, 150});
        ImGui::Begin("plot", nullptr, ImGuiWindowFlags_NoDecoration);
        framePlot(ms, 240, 34.0f, {240, 40}, "the last 240 frames, ms each");
        const ImU32 outline = ImGui::GetColorU32(ImGuiCol_FrameBg);
        const ImU32 lineColour = ImGui::GetColorU32(ImGuiCol_PlotHistogram);
        const ImU32 textColour = ImGui::GetColorU32(ImGuiCol_Text);
        ImGui::End();
        ImGui::Render();
        const ImDrawData& data = *ImGui::GetDrawData();
        for (int l = 0; l < data.CmdListsCount; ++l)
            for (const ImDrawVert& v : data.CmdLists[l]->VtxBuffer) {
                if (v.col == outline) frame_.add(v.pos);
                if (v.col == lineColour) line_.add(v.pos);
                if (v.col == textColour) text_.push_back(v.pos);
            }
    }

    ImGuiContext* context_;
    Box frame_, line_;
    std::vector<ImVec2> text_;
};

TEST_F(Plot, ASteadyLineLiesInsideAndSaysItsValue) {
    draw(std::vector<float>(240, 1000.0f / 60));
    ASSERT_LT(frame_.left, frame_.right);
    ASSERT_LT(line_.left, line_.right) << "no line drawn";
    const float height = frame_.bottom - frame_.top, width = frame_.right - frame_.left;
    // 16.7 of 34: about half-way, far from both borders.
    EXPECT_GT(line_.top, frame_.top + 0.3f * height);
    EXPECT_LT(line_.bottom, frame_.bottom - 0.3f * height);
    EXPECT_LT(line_.left, frame_.left + 0.02f * width);  // a full history spans the plot
    EXPECT_GT(line_.right, frame_.right - 0.02f * width);
    // The value's glyphs ("16.7": four quads) inside the plot, in its right half.
    const auto inside = std::count_if(text_.begin(), text_.end(), [&](ImVec2 p) {
        return p.x > frame_.left + 0.5f * width && p.x < frame_.right && p.y > frame_.top &&
               p.y < frame_.bottom;
    });
    EXPECT_GE(inside, 4 * 4) << "no value written beside the line";
}

TEST_F(Plot, TheLineGrowsFromTheRight) {
    draw(std::vector<float>(24, 1000.0f / 60));  // a tenth of the history
    const float width = frame_.right - frame_.left;
    ASSERT_LT(line_.left, line_.right) << "no line drawn";
    EXPECT_GT(line_.left, frame_.right - 0.15f * width);
    EXPECT_LT(line_.left, frame_.right - 0.05f * width);
    EXPECT_GT(line_.right, frame_.right - 0.02f * width);
}

}  // namespace
}  // namespace crystals
