// The option table and the parser generated from it. Each entry holds the option's names, its
// value syntax, its help line and a parse function; parseOptions and usageText only walk the
// table, so adding an option is adding one row.
#include "app/options.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>

#include "render/builtin_effects.hpp"
#include "scene/camera.hpp"

namespace crystals {
namespace {

constexpr std::array<const char*, 45> kScriptKeyNames{
    "A",      "B",   "C",   "D",  "E",    "F",    "G",     "H",     "I",    "J", "K", "L",
    "M",      "N",   "O",   "P",  "Q",    "R",    "S",     "T",     "U",    "V", "W", "X",
    "Y",      "Z",   "0",   "1",  "2",    "3",    "4",     "5",     "6",    "7", "8", "9",
    "Escape", "F11", "F12", "Up", "Down", "Left", "Right", "Space", "Enter"};
// A sanity bound; the device's own limit (checked once it is chosen) is usually lower.
constexpr uint32_t kMaxImageSide = 65536;

// The option as the user spelled it ("--msaa", "-a"): error messages start with it.
using ParseFn = void (*)(Options& options, std::string_view value, const std::string& name);

struct OptionSpec {
    const char* longName;   // without "--", or nullptr
    char shortName;         // without "-", or 0
    const char* valueName;  // nullptr for a flag
    const char* help;       // "{effects}" expands to the effect names
    ParseFn parse;
};

[[noreturn]] void fail(const std::string& name, std::string_view expected, std::string_view got) {
    std::string message = name + ": expected ";
    message += expected;
    message += ", got \"";
    message += got;
    message += '"';
    throw UsageError(message);
}

std::string_view trim(std::string_view text) {
    while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
    while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
    return text;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> parts;
    size_t begin = 0;
    while (true) {
        const size_t end = text.find(separator, begin);
        parts.push_back(text.substr(begin, end == std::string_view::npos ? end : end - begin));
        if (end == std::string_view::npos) return parts;
        begin = end + 1;
    }
}

// Digits only (no sign, no space), within [min, max]; nullopt otherwise.
std::optional<uint64_t> toUnsigned(std::string_view text, uint64_t min, uint64_t max) {
    if (text.empty() || text.size() > 19) return std::nullopt;
    uint64_t value = 0;
    for (const char c : text) {
        if (c < '0' || c > '9') return std::nullopt;
        value = value * 10 + static_cast<uint64_t>(c - '0');
    }
    if (value < min || value > max) return std::nullopt;
    return value;
}

std::optional<float> toFloat(std::string_view text) {
    text = trim(text);
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    float value = 0.0f;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
        !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

uint64_t parseInteger(std::string_view value, const std::string& name, uint64_t min, uint64_t max) {
    if (auto parsed = toUnsigned(value, min, max)) return *parsed;
    const bool unbounded = max == std::numeric_limits<uint32_t>::max();
    fail(name,
         unbounded ? "an integer >= " + std::to_string(min)
                   : "an integer " + std::to_string(min) + ".." + std::to_string(max),
         value);
}

std::optional<glm::vec3> toVec3(std::string_view text) {
    const auto parts = split(text, ',');
    if (parts.size() != 3) return std::nullopt;
    glm::vec3 v{};
    for (int i = 0; i < 3; ++i) {
        const auto c = toFloat(parts[static_cast<size_t>(i)]);
        if (!c) return std::nullopt;
        v[i] = *c;
    }
    return v;
}

void parseSize(Options& o, std::string_view value, const std::string& name) {
    const size_t x = value.find_first_of("xX");
    const std::string expected = "WIDTHxHEIGHT with each 1.." + std::to_string(kMaxImageSide);
    if (x == std::string_view::npos) fail(name, expected, value);
    const auto w = toUnsigned(value.substr(0, x), 1, kMaxImageSide);
    const auto h = toUnsigned(value.substr(x + 1), 1, kMaxImageSide);
    if (!w || !h) fail(name, expected, value);
    o.width = static_cast<uint32_t>(*w);
    o.height = static_cast<uint32_t>(*h);
}

void parseFrames(Options& o, std::string_view value, const std::string& name) {
    o.frames =
        static_cast<uint32_t>(parseInteger(value, name, 1, std::numeric_limits<uint32_t>::max()));
    o.framesGiven = true;
}

// Where the conversion of a frame pattern lies; a validated --out has at most one.
struct Conversion {
    size_t begin = 0, end = 0;  // [begin, end) covers "%...d"
    bool leftAlign = false, zeroPad = false, plus = false, space = false;
    int width = 0, precision = -1;
    char type = 'd';  // d, i or u
};

// Scans `out` for % uses. Returns the number of integer conversions found (first one in `conv`),
// or -1 for any other % use (a text that is not a valid name or pattern).
int scanPattern(std::string_view out, Conversion& conv) {
    int count = 0;
    for (size_t i = 0; i < out.size(); ++i) {
        if (out[i] != '%') continue;
        if (i + 1 < out.size() && out[i + 1] == '%') {
            ++i;
            continue;
        }
        Conversion c;
        c.begin = i;
        size_t j = i + 1;
        for (; j < out.size() && std::string_view("-0+ ").find(out[j]) != std::string_view::npos;
             ++j) {
            c.leftAlign |= out[j] == '-';
            c.zeroPad |= out[j] == '0';
            c.plus |= out[j] == '+';
            c.space |= out[j] == ' ';
        }
        size_t digits = 0;
        for (; j < out.size() && out[j] >= '0' && out[j] <= '9' && digits < 3; ++j, ++digits)
            c.width = c.width * 10 + (out[j] - '0');
        if (j < out.size() && out[j] == '.') {
            c.precision = 0;
            digits = 0;
            for (++j; j < out.size() && out[j] >= '0' && out[j] <= '9' && digits < 3; ++j, ++digits)
                c.precision = c.precision * 10 + (out[j] - '0');
        }
        if (j >= out.size() || std::string_view("diu").find(out[j]) == std::string_view::npos)
            return -1;
        c.type = out[j];
        c.end = j + 1;
        if (count == 0) conv = c;
        ++count;
        i = j;
    }
    return count;
}

void parseOut(Options& o, std::string_view value, const std::string& name) {
    Conversion conv;
    const int count = value.empty() ? -1 : scanPattern(value, conv);
    if (count < 0 || count > 1) {
        fail(name,
             "a PNG path, or a pattern with exactly one integer conversion such as "
             "frame-%04d.png (%% for a literal %)",
             value);
    }
    o.out = std::string(value);
    o.outGiven = true;
}

void parseEvents(Options& o, std::string_view value, const std::string& name) {
    std::vector<KeyEvent> events;
    for (const std::string_view rawItem : split(value, ',')) {
        const std::string_view item = trim(rawItem);
        const size_t at = item.find('@');
        const char key = item.empty() ? '\0' : item[0];
        const char upper = (key >= 'a' && key <= 'z') ? static_cast<char>(key - 'a' + 'A') : key;
        const auto frame = at == 1
                               ? toUnsigned(item.substr(2), 0, std::numeric_limits<uint32_t>::max())
                               : std::nullopt;
        if ((upper != 'F' && upper != 'G' && upper != 'H') || !frame) {
            throw UsageError(name + ": bad item \"" + std::string(item) +
                             "\": expected KEY@FRAME with KEY one of F, G, H and FRAME >= 0, "
                             "as in \"F@0,G@12\"");
        }
        events.push_back({upper, static_cast<uint32_t>(*frame)});
    }
    // Playback walks the events in frame order; stable, so same-frame events keep theirs.
    std::stable_sort(events.begin(), events.end(),
                     [](const KeyEvent& a, const KeyEvent& b) { return a.frame < b.frame; });
    o.events = std::move(events);
}

std::string effectList() {
    std::string list;
    for (const char* effect : builtinEffectNames()) {
        if (!list.empty()) list += ", ";
        list += effect;
    }
    return list;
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
        const bool valid =
            !item.empty() && item != "none" && std::all_of(item.begin(), item.end(), [](char c) {
                return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '_' || c == '-' || c == '.';
            });
        if (!valid) {
            const std::string what = item == "none"
                                         ? "\"none\" must stand alone"
                                         : "bad effect name \"" + std::string(item) + "\"";
            throw UsageError(
                name + ": " + what +
                "; expected a comma-separated list of effect names (built in: " + effectList() +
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
    if (value.empty()) fail(name, "the path of a GL 3.3 fragment shader", value);
    o.chain.push_back({EffectEntry::Kind::File, std::string(value)});
    o.effects.emplace_back(value);
}

void parseShaderDir(Options& o, std::string_view value, const std::string& name) {
    if (value.empty()) fail(name, "a folder laid out like shaders/ (scene/, post/)", value);
    o.shaderDir = std::string(value);
}

void parseCamera(Options& o, std::string_view value, const std::string& name) {
    const auto halves = split(value, ':');
    const char* expected = "X,Y,Z:DX,DY,DZ (finite numbers, non-zero direction)";
    if (halves.size() != 2) fail(name, expected, value);
    const auto position = toVec3(halves[0]);
    const auto direction = toVec3(halves[1]);
    if (!position || !direction || *direction == glm::vec3(0.0f) ||
        !std::isfinite(glm::length(*direction))) {
        fail(name, expected, value);
    }
    // The window's moves keep the camera in this sphere; a start outside it is refused too.
    if (!(glm::length(*position) <= kCameraLimitRadius))
        fail(name, "a position X,Y,Z at most 9 from the origin (the camera's sphere)", value);
    o.camera = CameraPose{*position, *direction};
}

void parseFov(Options& o, std::string_view value, const std::string& name) {
    const auto fov = toFloat(value);
    if (!fov || !(*fov > 0.0f && *fov < 180.0f))
        fail(name, "degrees in (0, 180), exclusive", value);
    o.fovDegrees = *fov;
}

void parseMsaa(Options& o, std::string_view value, const std::string& name) {
    const auto samples = toUnsigned(value, 0, 64);
    if (!samples || (*samples > 1 && (*samples & (*samples - 1)) != 0))
        fail(name, "a sample count 0..64 that is 0, 1 (both off) or a power of two", value);
    o.msaa = *samples <= 1 ? 1 : static_cast<uint32_t>(*samples);
}

void parseGpu(Options& o, std::string_view value, const std::string& name) {
    if (trim(value).empty()) fail(name, "a device index or a name", value);
    o.gpu = std::string(value);
}

void parseAssets(Options& o, std::string_view value, const std::string& name) {
    if (value.empty()) fail(name, "the path of a RES archive", value);
    o.assets = std::string(value);
}

void parseLogLevel(Options& o, std::string_view value, const std::string& name) {
    o.logLevel = static_cast<int>(parseInteger(value, name, 0, 5));
}

// Options of the window alone are remembered, so that a headless run can say it ignores them.
void windowOnly(Options& o, const std::string& name) {
    if (std::find(o.windowOnly.begin(), o.windowOnly.end(), name) == o.windowOnly.end())
        o.windowOnly.push_back(name);
}

void parseSensitivity(Options& o, std::string_view value, const std::string& name) {
    o.sensitivity = static_cast<int>(parseInteger(value, name, 0, 100));
    windowOnly(o, name);
}

void parseVsync(Options& o, std::string_view value, const std::string& name) {
    if (value != "on" && value != "off") fail(name, "on or off", value);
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
        fail(name, "auto, swapchain or x11", value);
}

// Returns false when `text` is not "A" SEP "B" with both integers in [min, max].
bool toPair(std::string_view text, char separator, int min, int max, int& a, int& b) {
    const size_t at = text.find(separator);
    if (at == std::string_view::npos) return false;
    auto number = [&](std::string_view t, int& out) {
        const bool negative = !t.empty() && t.front() == '-';
        const auto magnitude = toUnsigned(negative ? t.substr(1) : t, 0, 1u << 20);
        if (!magnitude) return false;
        out = negative ? -static_cast<int>(*magnitude) : static_cast<int>(*magnitude);
        return out >= min && out <= max;
    };
    return number(text.substr(0, at), a) && number(text.substr(at + 1), b);
}

void parseScript(Options& o, std::string_view value, const std::string& name) {
    using Kind = ScriptStep::Kind;
    std::vector<ScriptStep> steps;
    for (const std::string_view rawItem : split(value, ',')) {
        const std::string_view item = trim(rawItem);
        const size_t at = item.rfind('@');
        const auto frame =
            at == std::string_view::npos
                ? std::nullopt
                : toUnsigned(item.substr(at + 1), 0, std::numeric_limits<uint32_t>::max());
        const std::string_view action = item.substr(0, at);
        ScriptStep step{Kind::Tap, {}, 0, 0, static_cast<uint32_t>(frame.value_or(0))};
        bool ok = frame.has_value() && !action.empty();
        if (!ok) {
            // no frame or no action: reported below
        } else if (action.substr(0, 5) == "size=") {
            step.kind = Kind::Size;
            ok = toPair(action.substr(5), 'x', 1, static_cast<int>(kMaxImageSide), step.x, step.y);
        } else if (action.substr(0, 5) == "drag=") {
            step.kind = Kind::Drag;
            ok = toPair(action.substr(5), ':', -65536, 65536, step.x, step.y);
        } else if (action == "iconify" || action == "restore" || action == "close") {
            step.kind = action == "iconify"   ? Kind::Iconify
                        : action == "restore" ? Kind::Restore
                                              : Kind::Close;
        } else {
            std::string_view key = action;
            if (key.front() == '+' || key.front() == '-') {
                step.kind = key.front() == '+' ? Kind::Press : Kind::Release;
                key.remove_prefix(1);
            }
            ok = std::find(kScriptKeyNames.begin(), kScriptKeyNames.end(), key) !=
                 kScriptKeyNames.end();
            step.key = std::string(key);
        }
        if (!ok)
            throw UsageError(name + ": bad item \"" + std::string(item) +
                             "\": expected ACTION@FRAME, ACTION a key (A..Z, 0..9, Escape, F11, "
                             "F12, Up, Down, Left, Right, Space, Enter; +KEY holds it, -KEY "
                             "releases it), size=WxH, drag=DX:DY, iconify, restore or close");
        steps.push_back(step);
    }
    std::stable_sort(steps.begin(), steps.end(),
                     [](const ScriptStep& a, const ScriptStep& b) { return a.frame < b.frame; });
    o.script = std::move(steps);
}

// The table: --help lists the options in this order.
const OptionSpec kOptions[] = {
    {"help", 'h', nullptr, "Print this help and exit.",
     [](Options& o, std::string_view, const std::string&) { o.help = true; }},
    {"version", 0, nullptr, "Print the version and exit.",
     [](Options& o, std::string_view, const std::string&) { o.version = true; }},
    {"list-gpus", 0, nullptr, "List the Vulkan devices and exit.",
     [](Options& o, std::string_view, const std::string&) { o.listGpus = true; }},
    {"gpu", 0, "INDEX|NAME", "Use this device (index from --list-gpus, or part of its name).",
     parseGpu},
    {"validate", 0, nullptr, "Enable the Vulkan validation layers.",
     [](Options& o, std::string_view, const std::string&) { o.validate = true; }},
    {"log-level", 'l', "N",
     "Log level 0..5: 0 debug, 1 normal, 2 info, 3 warning, 4 error, "
     "5 critical (default 1).",
     parseLogLevel},
    {"assets", 0, "ARCHIVE", "Read the assets from this RES archive instead of the built-in one.",
     parseAssets},
    {"headless", 0, nullptr, "Render off-screen, without a window, and write PNG files.",
     [](Options& o, std::string_view, const std::string&) { o.headless = true; }},
    {"size", 0, "WxH",
     "Image or window size, each side 1..65536 and within the device's limits (default 1280x720).",
     parseSize},
    {"frames", 0, "N", "Frames to render, N >= 1 (headless: default 1; the window closes after N).",
     parseFrames},
    {"out", 0, "PATH",
     "Output: one PNG (the last frame), or a pattern such as frame-%04d.png (every frame); "
     "headless default crystals.png. In the window the last frame is that of --frames.",
     parseOut},
    {"events", 0, "LIST", "Key presses by frame, e.g. \"F@0,G@12,H@30\" (keys F, G, H).",
     parseEvents},
    {"benchmark", 0, nullptr, "Render as fast as possible and report frame times.",
     [](Options& o, std::string_view, const std::string&) { o.benchmark = true; }},
    {"effects", 0, "LIST",
     "Append effects to the post-processing chain, in order: built in ({effects}) or programs "
     "of the --assets archive; none empties the chain (the default).",
     parseEffects},
    {"effect", 0, "FILE",
     "Append a GL 3.3 fragment shader (in vec2 TexCoords; uniform sampler2D screenTexture) to "
     "the chain, compiled at run time and reloaded when the file changes. Repeatable.",
     parseEffectFile},
    {"shader-dir", 0, "DIR",
     "Compile the engine's shaders from DIR (laid out like shaders/) instead of the built-in "
     "programs, and reload them when they change.",
     parseShaderDir},
    {"camera", 0, "X,Y,Z:DX,DY,DZ",
     "Start the camera at X,Y,Z (at most 9 from the origin) looking along DX,DY,DZ.", parseCamera},
    {"fov", 0, "DEG", "Vertical field of view in degrees, 0 < DEG < 180 (default 58.3).", parseFov},
    {"msaa", 'a', "N", "Multisampling: 0 or 1 off (the default), else a power of two up to 64.",
     parseMsaa},
    {"fullscreen", 'f', nullptr, "Full screen on the primary monitor.",
     [](Options& o, std::string_view, const std::string& name) {
         o.fullscreen = true;
         windowOnly(o, name);
     }},
    {"sensitivity", 's', "N", "Gamepad sensitivity 0..100 (default 100).", parseSensitivity},
    {"vsync", 0, "on|off", "Wait for the display's refresh (default on).", parseVsync},
    {"present", 0, "auto|swapchain|x11",
     "How frames reach the window: the Vulkan swapchain, or x11: read back and put to the X "
     "window in small requests, what a CPU device needs on an X server without DRI3, where "
     "Mesa's swapchain sends each frame as one request the server is slow to take (default "
     "auto: x11 there, else swapchain).",
     parsePresent},
    {"script", 0, "LIST",
     "Window test hook: input by frame, e.g. \"F@10,size=640x360@20,P@40,Escape@41\"; frame "
     "k then runs at k/60 s, as headless.",
     parseScript},
};

const OptionSpec* findLong(std::string_view name) {
    for (const OptionSpec& spec : kOptions)
        if (spec.longName != nullptr && name == spec.longName) return &spec;
    return nullptr;
}

const OptionSpec* findShort(char name) {
    for (const OptionSpec& spec : kOptions)
        if (spec.shortName != 0 && spec.shortName == name) return &spec;
    return nullptr;
}

}  // namespace

std::span<const char* const> scriptKeyNames() {
    return kScriptKeyNames;
}

Options parseOptions(std::span<const char* const> args) {
    Options options;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string_view arg = args[i] != nullptr ? args[i] : "";
        const OptionSpec* spec = nullptr;
        std::string name;  // as spelled, without any "=value"
        std::optional<std::string_view> inlineValue;
        if (arg.size() > 2 && arg.substr(0, 2) == "--") {
            const size_t eq = arg.find('=');
            name = std::string(arg.substr(0, eq));
            if (eq != std::string_view::npos) inlineValue = arg.substr(eq + 1);
            spec = findLong(std::string_view(name).substr(2));
        } else if (arg.size() >= 2 && arg[0] == '-' && arg[1] != '-') {
            name = std::string(arg.substr(0, 2));
            spec = findShort(arg[1]);
            // "-a4" and "-a=4" for options with a value; a flag takes nothing after its letter.
            if (arg.size() > 2) {
                if (spec != nullptr && spec->valueName == nullptr) spec = nullptr;
                inlineValue = arg.substr(arg[2] == '=' ? 3 : 2);
            }
            if (spec == nullptr) name = std::string(arg);
        } else {
            throw UsageError("unexpected argument \"" + std::string(arg) +
                             "\" (options start with - or --; see --help)");
        }
        if (spec == nullptr) throw UsageError("unknown option \"" + name + "\" (see --help)");

        if (spec->valueName == nullptr) {
            if (inlineValue)
                throw UsageError(name + ": takes no value, got \"" + std::string(*inlineValue) +
                                 '"');
            spec->parse(options, {}, name);
            continue;
        }
        std::string_view value;
        if (inlineValue) {
            value = *inlineValue;
        } else {
            // A following "--option" means the value was forgotten; "-1,2,3:..." is a value.
            const bool missing = i + 1 >= args.size() || args[i + 1] == nullptr ||
                                 std::string_view(args[i + 1]).substr(0, 2) == "--";
            if (missing)
                throw UsageError(name + ": missing value (expected " + spec->valueName + ")");
            value = args[++i];
        }
        spec->parse(options, value, name);
    }
    const bool window = !options.headless && !options.benchmark && !options.listGpus;
    if (!window && !options.listGpus && !options.script.empty())
        throw UsageError(
            "--script drives the window; off screen, --events presses F, G, H by "
            "frame");
    if (window && options.outGiven && !options.framesGiven && !isFramePattern(options.out))
        throw UsageError(
            "--out: in the window the frame written is the last of --frames N; add "
            "--frames, or give a pattern such as frame-%04d.png for every frame");
    return options;
}

std::string usageText() {
    std::vector<std::pair<std::string, std::string>> rows;
    size_t column = 0;
    for (const OptionSpec& spec : kOptions) {
        std::string left = spec.shortName != 0 ? std::string("-") + spec.shortName : "  ";
        if (spec.longName != nullptr) {
            left += spec.shortName != 0 ? ", --" : "  --";
            left += spec.longName;
        }
        if (spec.valueName != nullptr) {
            left += ' ';
            left += spec.valueName;
        }
        std::string help = spec.help;
        if (const size_t at = help.find("{effects}"); at != std::string::npos)
            help.replace(at, 9, effectList());
        column = std::max(column, left.size());
        rows.emplace_back(std::move(left), std::move(help));
    }
    std::string text =
        "Usage: crystals [OPTIONS]\n"
        "The crystals scene: three animated crystals in a skybox (keys F, G, H animate them).\n"
        "Values go as --option VALUE or --option=VALUE.\n\nOptions:\n";
    // Help lines wrap at 100 columns, continuation lines aligned under the help column.
    constexpr size_t kWidth = 100;
    const size_t indent = column + 4;
    for (const auto& [left, help] : rows) {
        std::string line = "  " + left;
        line.append(indent - line.size(), ' ');
        size_t lineStart = 0;
        for (const std::string_view word : split(help, ' ')) {
            if (line.size() - lineStart > indent &&
                line.size() - lineStart + 1 + word.size() > kWidth) {
                line += '\n';
                lineStart = line.size();
                line.append(indent, ' ');
            } else if (line.size() - lineStart > indent) {
                line += ' ';
            }
            line += word;
        }
        text += line;
        text += '\n';
    }
    return text;
}

bool isFramePattern(const std::string& out) {
    Conversion conv;
    return scanPattern(out, conv) == 1;
}

std::string framePath(const std::string& out, uint32_t frame) {
    Conversion conv;
    const int count = scanPattern(out, conv);
    std::string path;
    for (size_t i = 0; i < out.size(); ++i) {
        if (count == 1 && i == conv.begin) {
            std::string digits = std::to_string(frame);
            if (conv.precision >= 0 && digits.size() < static_cast<size_t>(conv.precision))
                digits.insert(0, static_cast<size_t>(conv.precision) - digits.size(), '0');
            if (conv.precision == 0 && frame == 0) digits.clear();  // printf's "%.0d" of 0
            const bool signedType = conv.type != 'u';  // printf ignores + and space for %u
            const std::string sign = !signedType ? "" : conv.plus ? "+" : conv.space ? " " : "";
            const size_t width = static_cast<size_t>(conv.width);
            const size_t length = sign.size() + digits.size();
            if (length >= width || conv.leftAlign) {
                path += sign + digits;
                if (length < width) path.append(width - length, ' ');
            } else if (conv.zeroPad && conv.precision < 0) {
                path += sign;
                path.append(width - length, '0');
                path += digits;
            } else {
                path.append(width - length, ' ');
                path += sign + digits;
            }
            i = conv.end - 1;
        } else if (out[i] == '%' && i + 1 < out.size() && out[i + 1] == '%') {
            path += '%';
            ++i;
        } else {
            path += out[i];
        }
    }
    return path;
}

}  // namespace crystals
