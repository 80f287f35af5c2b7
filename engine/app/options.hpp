// The command line of `crystals`, table-driven: every option, its value syntax, its range and
// its help line live in one table (options.cpp), from which parsing and --help are generated.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/effect_entry.hpp"

namespace crystals {

// A bad option or value: the message names the option and what was expected. Exit code 2.
class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct KeyEvent {
    char key;  // upper case: 'F', 'G', 'H'
    uint32_t frame;
};

// One step of a window test script (--script): what happens before frame `frame` is drawn.
struct ScriptStep {
    enum class Kind {
        Tap,      // key pressed and released
        Press,    // key held down ("+KEY")
        Release,  // key let go ("-KEY")
        Size,     // window resized to x by y ("size=WxH")
        Drag,     // left-button drag by x, y window units ("drag=DX:DY")
        Iconify,  // minimised
        Restore,  // restored from minimised
        Close,    // the window's close button
    };
    Kind kind;
    std::string key;  // Tap, Press, Release: a name from scriptKeyNames()
    int x = 0, y = 0;
    uint32_t frame = 0;
};

struct CameraPose {
    glm::vec3 position;
    glm::vec3 direction;  // non-zero
};

// How the window's frames reach the screen (--present).
enum class Presentation {
    Auto,       // X11 images for a CPU device on an X server without DRI3, else the swapchain
    Swapchain,  // the Vulkan swapchain (VK_KHR_swapchain)
    X11Images,  // read back and put to the X11 window in small requests (window/x11_image_present)
};

struct Options {
    bool help = false;
    bool version = false;
    bool listGpus = false;
    bool validate = false;
    bool headless = false;
    bool benchmark = false;
    int logLevel = 1;                     // -l N, 0..5
    uint32_t width = 1280, height = 720;  // --size WxH, each >= 1
    uint32_t frames = 1;                  // --frames N, >= 1
    std::string out = "crystals.png";     // --out PATH: one PNG, or a printf-style %d pattern
    // Given on the command line: the window then stops after --frames and writes --out.
    bool framesGiven = false, outGiven = false;
    std::vector<KeyEvent> events;  // --events "F@0,G@12"
    // The post-processing chain in command-line order: --effects names and --effect files.
    // "--effects none" empties the chain built so far.
    std::vector<EffectEntry> chain;
    std::vector<std::string> effects;      // one label per chain entry: its name or file path
    std::optional<std::string> shaderDir;  // --shader-dir DIR: engine shaders compiled from DIR
    std::optional<CameraPose> camera;      // --camera X,Y,Z:DX,DY,DZ
    float fovDegrees = 58.3f;              // --fov DEG, in (0, 180)
    uint32_t msaa = 1;                     // --msaa N / -a N: power of two; 0 and 1 mean off
    std::optional<std::string> gpu;        // --gpu INDEX|NAME
    std::optional<std::string> assets;     // --assets ARCHIVE
    // Window mode (desktop demo).
    bool fullscreen = false;                    // -f
    int sensitivity = 100;                      // -s N, 0..100
    bool vsync = true;                          // --vsync on|off
    Presentation present = Presentation::Auto;  // --present auto|swapchain|x11
    std::vector<ScriptStep> script;             // --script "F@10,P@40,Escape@41", in frame order
    // The window's own options given (-f, -s, --vsync, --present): headless says it ignores them.
    std::vector<std::string> windowOnly;
};

// The key names a --script may use: A..Z, 0..9, Escape, F11, F12, Up, Down, Left, Right,
// Space, Enter.
std::span<const char* const> scriptKeyNames();

// args excludes argv[0]. Throws UsageError.
Options parseOptions(std::span<const char* const> args);
std::string usageText();

// True when `out` holds one printf-style frame-number conversion such as %04d.
bool isFramePattern(const std::string& out);
// The file name for frame `frame` (the pattern expanded, or `out` itself).
std::string framePath(const std::string& out, uint32_t frame);

}  // namespace crystals
