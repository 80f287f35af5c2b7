#include "cli/option_values.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "cli/crystal_keys.hpp"
#include "cli/options.hpp"
#include "cli/text_values.hpp"
#include "cli/usage_error.hpp"
#include "render/programs/builtin_effects.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace crystals {
namespace {

uint64_t parseInteger(std::string_view value, const std::string& name, uint64_t min, uint64_t max) {
    if (auto parsed = toUnsigned(value, min, max)) return *parsed;
    const bool unbounded = max == std::numeric_limits<uint32_t>::max();
    failExpected(name,
                 unbounded ? "an integer >= " + std::to_string(min)
                           : "an integer " + std::to_string(min) + ".." + std::to_string(max),
                 value);
}

bool isEffectName(std::string_view item) {
    return !item.empty() && item != "none" && std::all_of(item.begin(), item.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               c == '_' || c == '-' || c == '.';
    });
}

// Options of the window alone are remembered, so that a headless run can say it ignores them.
void windowOnly(Options& o, const std::string& name) {
    if (std::find(o.windowOnly.begin(), o.windowOnly.end(), name) == o.windowOnly.end())
        o.windowOnly.push_back(name);
}

}  // namespace

std::string builtinEffectList() {
    std::string list;
    for (const char* effect : builtinEffectNames()) {
        if (!list.empty()) list += ", ";
        list += effect;
    }
    return list;
}

void parseSize(Options& o, std::string_view value, const std::string& name) {
    const size_t x = value.find_first_of("xX");
    const std::string expected = "WIDTHxHEIGHT with each 1.." + std::to_string(kMaxImageSide);
    if (x == std::string_view::npos) failExpected(name, expected, value);
    const auto w = toUnsigned(value.substr(0, x), 1, kMaxImageSide);
    const auto h = toUnsigned(value.substr(x + 1), 1, kMaxImageSide);
    if (!w || !h) failExpected(name, expected, value);
    o.width = static_cast<uint32_t>(*w);
    o.height = static_cast<uint32_t>(*h);
}

void parseFrames(Options& o, std::string_view value, const std::string& name) {
    o.frames =
        static_cast<uint32_t>(parseInteger(value, name, 1, std::numeric_limits<uint32_t>::max()));
}

void parseFirstFrame(Options& o, std::string_view value, const std::string& name) {
    o.firstFrame =
        static_cast<uint32_t>(parseInteger(value, name, 0, std::numeric_limits<uint32_t>::max()));
}

void parseOut(Options& o, std::string_view value, const std::string& name) {
    o.out = parseOutputTarget(value, name);
}

void parseEvents(Options& o, std::string_view value, const std::string& name) {
    std::vector<KeyEvent> events;
    for (const std::string_view rawItem : split(value, ',')) {
        const std::string_view item = trim(rawItem);
        const size_t at = item.find('@');
        const auto crystal = item.empty() ? std::nullopt : crystalForKey(item[0]);
        const auto frame = at == 1
                               ? toUnsigned(item.substr(2), 0, std::numeric_limits<uint32_t>::max())
                               : std::nullopt;
        if (!crystal || !frame) {
            throw UsageError(name + ": bad item \"" + std::string(item) +
                             "\": expected KEY@FRAME with KEY one of " + crystalKeyList() +
                             " and FRAME >= 0, as in \"F@0,G@12\"");
        }
        events.push_back({kCrystals[*crystal].key, static_cast<uint32_t>(*frame)});
    }
    // Playback walks the events in frame order; stable, so same-frame events keep theirs.
    std::stable_sort(events.begin(), events.end(),
                     [](const KeyEvent& a, const KeyEvent& b) { return a.frame < b.frame; });
    o.events = std::move(events);
}

// Names are checked when the renderer loads them (built-in, or in the --assets archive).
void parseEffects(Options& o, std::string_view value, const std::string& name) {
    if (value == "none") {
        o.chain.clear();
        o.effects.clear();
        return;
    }
    std::vector<std::string_view> items;
    for (const std::string_view rawItem : split(value, ',')) {
        const std::string_view item = trim(rawItem);
        if (!isEffectName(item)) {
            const std::string what = item == "none"
                                         ? "\"none\" must stand alone"
                                         : "bad effect name \"" + std::string(item) + "\"";
            throw UsageError(name + ": " + what +
                             "; expected a comma-separated list of effect names (built in: " +
                             builtinEffectList() +
                             ", or programs of the --assets archive), or none alone");
        }
        items.push_back(item);
    }
    for (const std::string_view item : items) {
        o.chain.push_back({EffectEntry::Kind::Named, std::string(item)});
        o.effects.emplace_back(item);
    }
}

void parseEffectFile(Options& o, std::string_view value, const std::string& name) {
    if (value.empty()) failExpected(name, "the path of a GL 3.3 fragment shader", value);
    o.chain.push_back({EffectEntry::Kind::File, std::string(value)});
    o.effects.emplace_back(value);
}

void parseShaderDir(Options& o, std::string_view value, const std::string& name) {
    if (value.empty()) failExpected(name, "a folder laid out like shaders/ (scene/, post/)", value);
    o.shaderDir = std::string(value);
}

constexpr float kMinCameraDirection = 1e-6f;

void parseCamera(Options& o, std::string_view value, const std::string& name) {
    const auto halves = split(value, ':');
    const char* expected = "X,Y,Z:DX,DY,DZ (finite numbers, non-zero direction)";
    if (halves.size() != 2) failExpected(name, expected, value);
    const auto position = toVec3(halves[0]);
    const auto direction = toVec3(halves[1]);
    if (!position || !direction || *direction == glm::vec3(0.0f) ||
        !std::isfinite(glm::length(*direction))) {
        failExpected(name, expected, value);
    }
    // A direction too short to normalise in single precision (its squared length underflows)
    // is refused rather than turned into NaN.
    if (!(glm::length(*direction) >= kMinCameraDirection))
        failExpected(name, "a direction DX,DY,DZ of length at least 1e-6", value);
    // The window's moves keep the camera in this sphere; a start outside it is refused too.
    if (!(glm::length(*position) <= kCameraLimitRadius))
        failExpected(name, "a position X,Y,Z at most 9 from the origin (the camera's sphere)",
                     value);
    o.camera = CameraPose{*position, *direction};
}

void parseTurn(Options& o, std::string_view value, const std::string& name) {
    int dx = 0, dy = 0;
    if (!toPair(value, ':', -65536, 65536, dx, dy))
        failExpected(name, "DX:DY, two whole numbers of pixels -65536..65536", value);
    o.turn = glm::ivec2(dx, dy);
}

void parseFov(Options& o, std::string_view value, const std::string& name) {
    const auto fov = toFloat(value);
    if (!fov || !(*fov > 0.0f && *fov < 180.0f))
        failExpected(name, "degrees in (0, 180), exclusive", value);
    o.fovDegrees = *fov;
}

void parseMsaa(Options& o, std::string_view value, const std::string& name) {
    const auto samples = toUnsigned(value, 0, 64);
    if (!samples || (*samples > 1 && (*samples & (*samples - 1)) != 0))
        failExpected(name, "a sample count 0..64 that is 0, 1 (both off) or a power of two", value);
    o.msaa = *samples <= 1 ? 1 : static_cast<uint32_t>(*samples);
}

void parseGpu(Options& o, std::string_view value, const std::string& name) {
    if (trim(value).empty()) failExpected(name, "a device index or a name", value);
    o.gpu = std::string(value);
}

void parseAssets(Options& o, std::string_view value, const std::string& name) {
    if (value.empty()) failExpected(name, "the path of a RES archive", value);
    o.assets = std::string(value);
}

void parseExportAssets(Options& o, std::string_view value, const std::string& name) {
    if (value.empty()) failExpected(name, "a folder to write the assets into", value);
    o.exportAssets = std::string(value);
}

void parseLogLevel(Options& o, std::string_view value, const std::string& name) {
    o.logLevel = static_cast<int>(parseInteger(value, name, 0, 5));
}

void parseFullscreen(Options& o, std::string_view, const std::string& name) {
    o.fullscreen = true;
    windowOnly(o, name);
}

void parseSensitivity(Options& o, std::string_view value, const std::string& name) {
    o.sensitivity = static_cast<int>(parseInteger(value, name, 0, 100));
    windowOnly(o, name);
}

void parseVsync(Options& o, std::string_view value, const std::string& name) {
    if (value != "on" && value != "off") failExpected(name, "on or off", value);
    o.vsync = value == "on";
    windowOnly(o, name);
}

void parsePresent(Options& o, std::string_view value, const std::string& name) {
    windowOnly(o, name);
    if (value == "auto")
        o.present = Presentation::Auto;
    else if (value == "swapchain")
        o.present = Presentation::Swapchain;
    else if (value == "x11")
        o.present = Presentation::X11Images;
    else
        failExpected(name, "auto, swapchain or x11", value);
}

void parseScriptOption(Options& o, std::string_view value, const std::string& name) {
    o.script = parseScript(value, name);
}

}  // namespace crystals
