#include "app/overlay/overlay_panel.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "app/overlay/overlay_plot.hpp"

namespace crystals {
namespace {

// The atlas region for text runs: about 40 lines of 1,000 texels, a frame's text twice over.
constexpr uint32_t kRunsWidth = 1016, kRunsHeight = 640;

const ImVec4 kChanging{1.0f, 0.85f, 0.25f, 1.0f};  // the entries the transformation moves

// A column-major glm matrix in rows, `changes` ([column][row]) highlighted. Plain text in
// the window's clip rectangle (no table, whose columns clip apart): one draw for the lot.
template <int N>
void matrixRows(const glm::mat<N, N, float>& m,
                const std::array<std::array<bool, 4>, 4>* changes = nullptr) {
    for (int row = 0; row < N; ++row)
        for (int column = 0; column < N; ++column) {
            if (column) ImGui::SameLine();
            // Whole numbers as "0", "1", "-1" (no "-0.000" for cos(90 degrees)): the structure
            // reads at a glance, and every glyph costs lavapipe a quad.
            const float v = m[column][row];
            const float whole = std::round(v);
            char text[16];
            if (std::abs(v - whole) < 5e-4f)
                std::snprintf(text, sizeof text, "%6.0f", whole == 0.0f ? 0.0f : whole);
            else
                std::snprintf(text, sizeof text, "%6.3f", v);
            if (changes && (*changes)[size_t(column)][size_t(row)])
                ImGui::TextColored(kChanging, "%s", text);
            else
                ImGui::TextUnformatted(text);
        }
    ImGui::Spacing();
}

// The last item's rectangle, as control `name` (OverlayPanel::controls).
void noteControl(std::vector<PanelControl>& controls, std::string name) {
    const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
    controls.push_back({std::move(name), {min.x, min.y}, {max.x, max.y}});
}

void crystalSection(const CrystalPanel& c, bool& showNormal, std::vector<PanelControl>& controls) {
    ImGui::Text("%.*s: %.*s", int(c.name.size()), c.name.data(), int(c.transformation.size()),
                c.transformation.data());
    ImGui::Text("%.*s = %.3f%.*s", int(c.parameter.size()), c.parameter.data(), c.value,
                int(c.unit.size()), c.unit.data());
    ImGui::SameLine();
    ImGui::Checkbox("normal", &showNormal);
    noteControl(controls, "normal " + std::string(c.name));
    matrixRows<4>(c.model, &c.changes);
    if (showNormal) matrixRows<3>(c.normalMatrix);
}

void cameraSection(const CameraPanel& camera, OverlayActions& actions,
                   std::vector<PanelControl>& controls) {
    ImGui::Text("position  %6.3f %6.3f %6.3f", camera.position.x, camera.position.y,
                camera.position.z);
    ImGui::Text("direction %6.3f %6.3f %6.3f", camera.direction.x, camera.direction.y,
                camera.direction.z);
    ImGui::TextUnformatted("view, then projection");
    matrixRows<4>(camera.view);
    matrixRows<4>(camera.projection);
    float fov = camera.fovDegrees;
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
    if (ImGui::SliderFloat("field of view", &fov, 10.0f, 120.0f, "%.1f deg"))
        actions.fovDegrees = fov;
    noteControl(controls, "field of view");
}

void frameSection(const FramePanel& frame) {
    ImGui::TextWrapped("%s", frame.device.c_str());
    ImGui::Text("frame %.2f ms, %.1f frames/s%s", frame.frameMs, frame.framesPerSecond,
                frame.fixedClock ? "," : "");
    if (frame.fixedClock) ImGui::TextUnformatted("fixed clock: frame k at k/60 s");
    const float top =
        std::max(34.0f, frame.history.empty()
                            ? 0.0f
                            : 1.2f * *std::max_element(frame.history.begin(), frame.history.end()));
    framePlot(frame.history, kFrameHistory, top,
              ImVec2(ImGui::GetContentRegionAvail().x, 40.0f * ImGui::GetIO().FontGlobalScale),
              "the last 240 frames, ms each");
}

// One row per effect: up, down, remove, and its checkbox.
void effectRows(const OverlayData& data, OverlayActions& actions,
                std::vector<PanelControl>& controls) {
    if (data.effects.empty()) ImGui::TextUnformatted("chain: none");
    const size_t count = data.effects.size();
    for (size_t i = 0; i < count; ++i) {
        ImGui::PushID(int(i));
        const std::string row = "effect " + std::to_string(i + 1);
        auto edit = [&](bool pressed, ChainEdit::Kind kind, const char* name) {
            if (pressed) actions.chainEdit = ChainEdit{kind, i, {}};
            noteControl(controls, row + " " + name);
        };
        ImGui::BeginDisabled(i == 0);
        edit(ImGui::ArrowButton("up", ImGuiDir_Up), ChainEdit::Kind::MoveUp, "up");
        ImGui::EndDisabled();
        ImGui::SameLine();
        ImGui::BeginDisabled(i + 1 == count);
        edit(ImGui::ArrowButton("down", ImGuiDir_Down), ChainEdit::Kind::MoveDown, "down");
        ImGui::EndDisabled();
        ImGui::SameLine();
        edit(ImGui::Button("x"), ChainEdit::Kind::Remove, "remove");
        ImGui::SameLine();
        bool on = data.effects[i].enabled;
        const std::string label = std::to_string(i + 1) + ": " + data.effects[i].label;
        if (ImGui::Checkbox(label.c_str(), &on)) actions.toggleEffect = i;
        noteControl(controls, row + " box");
        for (const UniformSlider& s : data.effects[i].sliders) {
            float v = s.value;
            ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
            if (ImGui::SliderFloat(s.label.c_str(), &v, s.min, s.max, "%.3f"))
                actions.uniform = UniformMove{i, s.uniform, s.component, v};
            noteControl(controls, row + " " + s.label);
        }
        ImGui::PopID();
    }
    ImGui::BeginDisabled(count >= kMaxChainEffects);
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
    const bool open = ImGui::BeginCombo("##add", "add a built-in effect");
    noteControl(controls, "add");
    if (open) {
        for (const std::string& name : data.builtins) {
            if (ImGui::Selectable(name.c_str()))
                actions.chainEdit = ChainEdit{ChainEdit::Kind::Append, 0, name};
            noteControl(controls, "add " + name);
        }
        ImGui::EndCombo();
    }
    ImGui::EndDisabled();
}

void effectsSection(const OverlayData& data, OverlayActions& actions,
                    std::vector<PanelControl>& controls) {
    effectRows(data, actions, controls);
    // Buttons, the chosen count lit: a radio button's two anti-aliased circles are ~70
    // triangles, a third of what the panel gave lavapipe.
    ImGui::TextUnformatted("MSAA");
    for (uint32_t n : data.sampleCounts) {
        ImGui::SameLine();
        const std::string label = std::to_string(n) + "x";
        const bool chosen = n == data.samples;
        if (chosen)
            ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
        if (ImGui::Button(label.c_str()) && !chosen) actions.samples = n;
        noteControl(controls, "MSAA " + label);
        if (chosen) ImGui::PopStyleColor();
    }
    bool vsync = data.vsync;
    ImGui::BeginDisabled(!data.vsyncLocked.empty());
    if (ImGui::Checkbox("vsync", &vsync)) actions.toggleVsync = true;
    noteControl(controls, "vsync");
    ImGui::EndDisabled();
    if (!data.vsyncLocked.empty()) {
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled) &&
            ImGui::IsMouseClicked(ImGuiMouseButton_Left))
            actions.vsyncLockedClicked = true;
        ImGui::TextWrapped("%s", data.vsyncLocked.c_str());
    }
}

}  // namespace

OverlayPanel::OverlayPanel() : context_(ImGui::CreateContext()) {
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // nothing written next to the program
    io.LogFilename = nullptr;
    font_ = buildOutlinedFont(*io.Fonts, kRunsWidth, kRunsHeight);
    runs_.emplace(*io.Fonts->Fonts[0], font_.atlas, font_.runs);
}

OverlayPanel::~OverlayPanel() {
    ImGui::DestroyContext(context_);
}

void OverlayPanel::applyScale(float scale) {
    if (scale == scale_) return;
    scale_ = scale;
    ImGuiStyle style;
    ImGui::StyleColorsDark(&style);
    // No window backgrounds: the shadowed text reads without them, and lavapipe blends every
    // pixel a background covers (they were half the overlay's cost). Tighter rows.
    style.Colors[ImGuiCol_WindowBg].w = 0.0f;
    // Nor title bar fills: the titles are shadowed text like the rest.
    for (ImGuiCol c : {ImGuiCol_TitleBg, ImGuiCol_TitleBgActive, ImGuiCol_TitleBgCollapsed})
        style.Colors[c].w = 0.0f;
    style.ItemSpacing.y = 2.0f;
    style.ScaleAllSizes(scale);
    ImGui::GetStyle() = style;
    ImGui::GetIO().FontGlobalScale = scale;
}

bool OverlayPanel::covers(glm::vec2 point) const {
    return std::any_of(windows_.begin(), windows_.end(), [&](const auto& w) {
        return point.x >= w[0].x && point.y >= w[0].y && point.x < w[1].x && point.y < w[1].y;
    });
}

void OverlayPanel::noteWindow() {
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    windows_.push_back({glm::vec2(pos.x, pos.y), glm::vec2(pos.x + size.x, pos.y + size.y)});
}

const OverlayFrame* OverlayPanel::build(const OverlayData& data, const OverlayInput& input,
                                        OverlayActions& actions) {
    ImGui::SetCurrentContext(context_);
    // ImGui sizes a window that fits its contents on its first frame without drawing it: that
    // frame is laid out twice, so that every frame shows the whole panel.
    if (!built_) {
        OverlayActions none;
        layOut(data, input, none);
        built_ = true;
    }
    layOut(data, input, actions);
    frame_.lists = ImGui::GetDrawData();
    frame_.atlasUpdates.clear();
    runs_->merge(*ImGui::GetDrawData(), frame_.atlasUpdates);
    return &frame_;
}

void OverlayPanel::layOut(const OverlayData& data, const OverlayInput& input,
                          OverlayActions& actions) {
    applyScale(input.contentScale > 0.0f ? input.contentScale : 1.0f);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = {input.displaySize.x, input.displaySize.y};
    displaySize_ = input.displaySize;
    io.DeltaTime = std::max(input.deltaSeconds, 1e-4f);
    io.MousePos = input.mouse ? ImVec2(input.mouse->x, input.mouse->y) : ImVec2(-FLT_MAX, -FLT_MAX);
    io.MouseDown[0] = input.mouseDown;
    ImGui::NewFrame();

    // The mathematics at the left, the frame and the controls at the top right.
    const ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                    (data.scrollBars ? 0 : ImGuiWindowFlags_NoScrollbar);
    const float width = std::min(250.0f * scale_, 0.5f * input.displaySize.x);
    ImGui::SetNextWindowPos({0.0f, 0.0f}, ImGuiCond_Always);
    // Only as tall as its contents, at most the frame (a scroll bar when they need more).
    ImGui::SetNextWindowSize({width, 0.0f}, ImGuiCond_Always);
    ImGui::SetNextWindowSizeConstraints({0.0f, 0.0f}, {width, input.displaySize.y});
    windows_.clear();
    controls_.clear();
    ImGui::Begin("The math on screen", nullptr, kFixed);
    noteWindow();
    // The animation buttons first, where they are whatever the sections below show.
    for (size_t i = 0; i < data.crystals.size(); ++i) {
        if (i) ImGui::SameLine();
        const CrystalPanel& c = data.crystals[i];
        const std::string label = std::string(1, c.key) + " " + std::string(c.verb);
        if (ImGui::Button(label.c_str())) actions.trigger = i;
        noteControl(controls_, std::string(1, c.key));
    }
    if (ImGui::CollapsingHeader("Crystals", ImGuiTreeNodeFlags_DefaultOpen))
        for (size_t i = 0; i < data.crystals.size(); ++i) {
            ImGui::PushID(int(i));
            crystalSection(data.crystals[i], showNormal_[i], controls_);
            ImGui::PopID();
        }
    if (ImGui::CollapsingHeader("Camera", ImGuiTreeNodeFlags_DefaultOpen))
        cameraSection(data.camera, actions, controls_);
    ImGui::End();

    const float frameWidth = std::min(250.0f * scale_, input.displaySize.x - width);
    ImGui::SetNextWindowPos({input.displaySize.x - frameWidth, 0.0f}, ImGuiCond_Always);
    ImGui::SetNextWindowSize({frameWidth, 0.0f}, ImGuiCond_Always);  // 0: the contents' height
    ImGui::SetNextWindowSizeConstraints({0.0f, 0.0f}, {frameWidth, input.displaySize.y});
    ImGui::Begin("Frame", nullptr, kFixed);
    noteWindow();
    frameSection(data.frame);
    effectsSection(data, actions, controls_);
    ImGui::End();
    ImGui::Render();
}

}  // namespace crystals
