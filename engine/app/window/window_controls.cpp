#include "app/window/window_controls.hpp"

#include <chrono>
#include <cstdio>
#include <string>

#include "app/overlay/overlay.hpp"
#include "app/window/window_stats.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "present/window_output.hpp"
#include "render/renderer.hpp"

namespace crystals {
namespace {

// " (remade in 12.3 ms)": what a change on the panel stalled the frames for, wait included.
std::string remadeIn(std::chrono::steady_clock::time_point start) {
    char text[48];
    std::snprintf(
        text, sizeof text, " (remade in %.1f ms)",
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
    return text;
}

}  // namespace

bool toggleEffectAndLog(Renderer& renderer, size_t i, const Log& log) {
    if (i >= renderer.effectCount()) {
        log.info("key " + std::to_string(i + 1) + ": the chain has " +
                 std::to_string(renderer.effectCount()) + " effect(s)");
        return false;
    }
    renderer.setEffectEnabled(i, !renderer.effectEnabled(i));
    log.info("effect " + renderer.effectLabel(i) +
             (renderer.effectEnabled(i) ? " enabled" : " disabled"));
    return true;
}

bool editChainAndLog(Renderer& renderer, const ChainEdit& edit, const Log& log) {
    const auto start = std::chrono::steady_clock::now();
    const bool entry = edit.kind != ChainEdit::Kind::Append && edit.index < renderer.effectCount();
    const std::string label = entry ? renderer.effectLabel(edit.index) : "";
    try {
        renderer.editChain(edit);
    } catch (const Error& e) {
        log.error(std::string("overlay: the chain is unchanged: ") + e.what());
        return false;
    }
    log.info(describeChainEdit(edit, label) + "; chain: " + describeChain(renderer) +
             remadeIn(start));
    return true;
}

void setSamplesAndLog(Renderer& renderer, uint32_t samples, const Log& log) {
    const auto start = std::chrono::steady_clock::now();
    try {
        renderer.setSamples(static_cast<VkSampleCountFlagBits>(samples));
    } catch (const Error& e) {
        log.error(std::string("overlay: MSAA is unchanged: ") + e.what());
        return;
    }
    log.info("MSAA: " + std::to_string(renderer.samples()) + " sample(s) per pixel" +
             remadeIn(start));
}

void setVsyncAndLog(WindowOutput& output, Overlay& overlay, bool on, const Log& log) {
    const auto start = std::chrono::steady_clock::now();
    output.setVsync(on);
    overlay.setVsync(output.vsync(), output.vsyncLocked());
    log.info(std::string("vsync ") + (output.vsync() ? "on" : "off") + ": " + output.describe() +
             remadeIn(start));
}

}  // namespace crystals
