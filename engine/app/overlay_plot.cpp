#include "app/overlay_plot.hpp"

#include <algorithm>
#include <cmath>

namespace crystals {

void framePlot(const std::vector<float>& ms, float top, ImVec2 size, const char* label) {
    ImDrawList& draw = *ImGui::GetWindowDrawList();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 end(origin.x + size.x, origin.y + size.y);
    ImGui::Dummy(size);
    // An outline, not a fill: lavapipe would blend every pixel of the plot's area.
    draw.AddRect(origin, end, ImGui::GetColorU32(ImGuiCol_FrameBg));

    std::vector<ImVec2> points;
    points.reserve(ms.size());
    const float step = ms.size() > 1 ? size.x / float(ms.size() - 1) : 0.0f;
    for (size_t i = 0; i < ms.size(); ++i) {
        const float v = std::clamp(ms[i] / top, 0.0f, 1.0f);
        const ImVec2 p(origin.x + step * float(i), std::round(end.y - 1.0f - v * (size.y - 2.0f)));
        // A third point on the row of the last two: the run's segment grows instead.
        const size_t n = points.size();
        if (n >= 2 && points[n - 1].y == p.y && points[n - 2].y == p.y)
            points.back() = p;
        else
            points.push_back(p);
    }
    if (points.size() >= 2)
        draw.AddPolyline(points.data(), int(points.size()), ImGui::GetColorU32(ImGuiCol_PlotLines),
                         0, 1.0f);

    const ImVec2 text = ImGui::CalcTextSize(label);
    draw.AddText({origin.x + 0.5f * (size.x - text.x), origin.y + ImGui::GetStyle().FramePadding.y},
                 ImGui::GetColorU32(ImGuiCol_Text), label);
}

}  // namespace crystals
