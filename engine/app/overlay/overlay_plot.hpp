// The overlay's frame-time plot: one line through the frames' intervals, drawn with ImGui's
// draw list inside the current window. Unlike ImGui::PlotLines (a draw per frame, two
// triangles each, which lavapipe sets up one by one), points that fall on the same pixel row
// as their neighbours merge into one segment: a steady frame rate is a single line. So that
// a steady line (the fixed clock's, every frame 1/60 s) reads as a value and not as a border,
// the title goes above the plot, the newest value is written at the line's end and the scale's
// top in the corner, and the line grows from the right as the history fills.
#pragma once

#include <cstddef>
#include <vector>

#include <imgui.h>

namespace crystals {

// `ms` oldest first, the newest at the right edge, `capacity` intervals across the plot's
// width; 0 at the bottom, `top` at the top; `label` above the plot. Takes a line of text and
// `size` of the window's layout.
void framePlot(const std::vector<float>& ms, size_t capacity, float top, ImVec2 size,
               const char* label);

}  // namespace crystals
