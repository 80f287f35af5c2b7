// The command line of `crystals`: what each option sets, with its default. Every option, its
// value syntax and its help line live in one table (options.cpp) that parsing and --help walk
// (cli/option_parser.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "cli/output_target.hpp"
#include "cli/progress_option.hpp"
#include "cli/script_language.hpp"
#include "cli/usage_error.hpp"
#include "compare/image_compare.hpp"
#include "render/programs/effect_entry.hpp"
#include "render/programs/uniform_setting.hpp"
#include "scene/camera.hpp"

namespace crystals {

// The default image (headless) and window size.
inline constexpr uint32_t kDefaultWidth = 1280, kDefaultHeight = 720;
// --benchmark's timed frames without --frames (after one warm-up frame): enough for a p99.
inline constexpr uint32_t kBenchmarkFrames = 300;
// A sanity bound on --size and script sizes; the device's own limit (checked once it is
// chosen) is usually lower.
inline constexpr uint32_t kMaxImageSide = 65536;

struct KeyEvent {
    char key;  // upper case: a kCrystals key
    uint32_t frame;
};

struct CameraPose {
    glm::vec3 position;
    glm::vec3 direction;  // non-zero
};

// How the window's frames reach the screen (--present).
enum class Presentation {
    Auto,       // X11 images for a CPU device on an X server without DRI3, else the swapchain
    Swapchain,  // the Vulkan swapchain (VK_KHR_swapchain)
    X11Images,  // read back and put to the X11 window in small requests (present/x11_image_present)
};

// --compare EXPECTED ACTUAL: two PNG files or two folders of them.
struct ComparePaths {
    std::string expected, actual;
};

struct Options {
    bool help = false;
    bool version = false;
    bool listGpus = false;
    bool validate = false;
    bool headless = false;
    bool benchmark = false;
    int logLevel = 1;                                         // -l N, 0..5
    uint32_t width = kDefaultWidth, height = kDefaultHeight;  // --size WxH, each >= 1
    // Each option below is empty when not given; frameCount(), firstFrameNumber(), output()
    // and judgedBy() give what a run uses then. The window stops after --frames and writes --out.
    std::optional<uint32_t> frames;      // --frames N, >= 1
    std::optional<uint32_t> firstFrame;  // --first-frame K: frames K .. K + frameCount() - 1
    // --skip-existing: frames of the --out pattern already complete on disk are not drawn again
    bool skipExisting = false;
    std::optional<OutputTarget> out;  // --out PATH: one PNG, a %d pattern, a video
    // --progress PERIOD (or CRYSTALS_PROGRESS, applied by main): progress as lines for logs
    std::optional<ProgressPeriod> progress;
    std::vector<KeyEvent> events;  // --events "F@0,G@12"
    // --turn DX:DY (headless): frame k's camera turned k times by a drag of DX:DY pixels
    std::optional<glm::ivec2> turn;
    // The post-processing chain in command-line order: --effects names and --effect files.
    // "--effects none" empties the chain built so far.
    std::vector<EffectEntry> chain;
    std::vector<std::string> effects;       // one label per chain entry: its name or file path
    std::optional<std::string> shaderDir;   // --shader-dir DIR: engine shaders compiled from DIR
    std::vector<UniformSetting> uniforms;   // --uniform [EFFECT:]NAME=VALUE, in order
    std::optional<CameraPose> camera;       // --camera X,Y,Z:DX,DY,DZ
    float fovDegrees = kDefaultFovDegrees;  // --fov DEG, in (0, 180)
    bool overlay = false;                   // --overlay: the overlay shown from the start
    uint32_t msaa = 1;                      // --msaa N / -a N: power of two; 0 and 1 mean off
    std::optional<std::string> gpu;         // --gpu INDEX|NAME
    bool pipelineCache = true;              // off: --no-pipeline-cache
    std::optional<std::string> assets;      // --assets ARCHIVE
    // --export-assets DIR: the built-in assets written there as files
    std::optional<std::string> exportAssets;
    // --compare EXPECTED ACTUAL (docs/compare.md), with its outputs and tolerance.
    std::optional<ComparePaths> compare;
    std::optional<std::string> diffDir;    // --diff DIR: a heat map per pair that differs
    std::optional<std::string> reportDir;  // --report DIR: index.html, results.json, junit.xml
    // --min-psnr, --max-differing, --pixel-threshold: those given over the defaults
    std::optional<compare::Tolerance> tolerance;
    // --self-check: the reference cases drawn here and compared with the embedded references
    bool selfCheck = false;
    bool listStages = false;                   // --list-stages: what --self-check draws
    std::optional<std::string> referencesDir;  // --references DIR instead of the embedded ones
    // Window mode (desktop demo).
    bool fullscreen = false;                    // -f
    int sensitivity = 100;                      // -s N, 0..100
    bool vsync = true;                          // --vsync on|off
    Presentation present = Presentation::Auto;  // --present auto|swapchain|x11
    std::vector<ScriptStep> script;             // --script "F@10,P@40,Escape@41", in frame order
    // The window's own options given (-f, -s, --vsync, --present): headless says it ignores them.
    std::vector<std::string> windowOnly;

    // --frames, else kBenchmarkFrames for --benchmark, else 1.
    uint32_t frameCount() const { return frames.value_or(benchmark ? kBenchmarkFrames : 1); }
    uint32_t firstFrameNumber() const { return firstFrame.value_or(0); }
    // --out, else one PNG: crystals.png.
    const OutputTarget& output() const;
    compare::Tolerance judgedBy() const { return tolerance.value_or(compare::Tolerance{}); }
};

// args excludes argv[0]. Throws UsageError, for a bad value or a combination
// (cli/option_rules.hpp).
Options parseOptions(std::span<const char* const> args);
std::string usageText();

}  // namespace crystals
