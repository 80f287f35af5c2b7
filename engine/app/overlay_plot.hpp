// The overlay's frame-time plot: one line through the frames' intervals, drawn with ImGui's
// draw list inside the current window. Unlike ImGui::PlotLines (a draw per frame, two
// triangles each, which lavapipe sets up one by one), points that fall on the same pixel row
// as their neighbours merge into one segment: a steady frame rate is a single line.
#pragma once

#include <vector>

#include <imgui.h>

namespace crystals {

// `ms` oldest first, spread over the plot's width; 0 at the bottom, `top` at the top; `label`
// centred at the top. Takes `size` of the window's layout.
void framePlot(const std::vector<float>& ms, float top, ImVec2 size, const char* label);

}  // namespace crystals
