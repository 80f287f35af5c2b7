#include "app/overlay/overlay_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace crystals {
namespace {

// `text` in the plot's colour at `at`, moved inside [origin, end] horizontally.
void addValue(ImDrawList& draw, ImVec2 at, ImVec2 origin, ImVec2 end, const char* text) {
    const ImVec2 extent = ImGui::CalcTextSize(text);
    at.x = std::clamp(at.x, origin.x + 2.0f, end.x - extent.x - 2.0f);
    draw.AddText(at, ImGui::GetColorU32(ImGuiCol_Text), text);
}

}  // namespace

void framePlot(const std::vector<float>& ms, size_t capacity, float top, ImVec2 size,
               const char* label) {
    ImGui::TextUnformatted(label);
    ImDrawList& draw = *ImGui::GetWindowDrawList();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 end(origin.x + size.x, origin.y + size.y);
    ImGui::Dummy(size);
    // An outline, not a fill: lavapipe would blend every pixel of the plot's area. The line in
    // the histogram colour, which reads over a bright sky as the grey of lines does not.
    draw.AddRect(origin, end, ImGui::GetColorU32(ImGuiCol_FrameBg));

    std::vector<ImVec2> points;
    points.reserve(ms.size());
    const size_t slots = std::max(capacity, ms.size());
    const float step = slots > 1 ? size.x / float(slots - 1) : 0.0f;
    const float left = end.x - step * float(ms.size() > 0 ? ms.size() - 1 : 0);
    for (size_t i = 0; i < ms.size(); ++i) {
        const float v = std::clamp(ms[i] / top, 0.0f, 1.0f);
        // On a pixel row's centre: a thin quad along a row edge is cut by its own diagonal.
        const ImVec2 p(left + step * float(i),
                       std::round(end.y - 1.0f - v * (size.y - 2.0f)) + 0.5f);
        // A third point on the row of the last two: the run's segment grows instead.
        const size_t n = points.size();
        if (n >= 2 && points[n - 1].y == p.y && points[n - 2].y == p.y)
            points.back() = p;
        else
            points.push_back(p);
    }
    if (points.size() >= 2)
        draw.AddPolyline(points.data(), int(points.size()),
                         ImGui::GetColorU32(ImGuiCol_PlotHistogram), 0, 1.0f);

    // The scale's top in the corner; the newest value over the line's end (under it when the
    // line runs high), so that a flat line says what it is.
    char text[32];
    const float lineHeight = ImGui::GetTextLineHeight();
    std::snprintf(text, sizeof text, "%.0f", top);
    draw.AddText({origin.x + 2.0f, origin.y + 1.0f}, ImGui::GetColorU32(ImGuiCol_TextDisabled),
                 text);
    if (ms.empty()) return;
    std::snprintf(text, sizeof text, "%.1f", ms.back());
    const float y = points.back().y;
    const float above = y - lineHeight - 1.0f;
    const ImVec2 extent = ImGui::CalcTextSize(text);
    addValue(draw, {end.x - extent.x - 2.0f, above >= origin.y ? above : y + 2.0f}, origin, end,
             text);
}

}  // namespace crystals
