// The options of `crystals`: one row each (cli/option_parser.hpp), and the text of --help.
#include "cli/options.hpp"

#include <array>
#include <charconv>

#include "cli/compare_options.hpp"
#include "cli/crystal_keys.hpp"
#include "cli/option_parser.hpp"
#include "cli/option_rules.hpp"
#include "cli/option_values.hpp"
#include "cli/progress_option.hpp"
#include "cli/uniform_option.hpp"

namespace crystals {
namespace {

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
    {"no-pipeline-cache", 0, nullptr,
     "Neither read nor write the pipeline cache (kept in $XDG_CACHE_HOME/crystals, else "
     "~/.cache/crystals, one file per device and driver).",
     [](Options& o, std::string_view, const std::string&) { o.pipelineCache = false; }},
    {"log-level", 'l', "N",
     "Log level 0..5, the least severe shown (lower shows more): 0 debug, 1 info (the "
     "default: the device, reloads), 2 normal (results: files written), 3 warning, 4 error, "
     "5 critical.",
     parseLogLevel},
    {"assets", 0, "ARCHIVE", "Read the assets from this RES archive instead of the built-in one.",
     parseAssets},
    {"export-assets", 0, "DIR",
     "Write the built-in assets as files under DIR (new or empty) and exit: a starting point "
     "for an --assets archive (resgen -o mod.res -C DIR $(cd DIR && find . -type f)).",
     parseExportAssets},
    {"headless", 0, nullptr, "Render off-screen, without a window, and write PNG files.",
     [](Options& o, std::string_view, const std::string&) { o.headless = true; }},
    {"size", 0, "WxH",
     "Image or window size, each side 1..65536 and within the device's limits (default {size}).",
     parseSize},
    {"frames", 0, "N", "Frames to render, N >= 1 (headless: default 1; the window closes after N).",
     parseFrames},
    {"first-frame", 0, "K",
     "Headless: start at frame K >= 0 (at time K/60 s; --events keep their frame numbers), so "
     "that separate runs each draw a piece of one sequence (--out a pattern or a video).",
     parseFirstFrame},
    {"skip-existing", 0, nullptr,
     "Headless, --out a pattern: keep every frame whose file already exists as a complete PNG "
     "of this --size, and render only the others, so that a piece that was killed or requeued "
     "resumes; a truncated, corrupt or wrong-size file is rendered again, with a warning.",
     [](Options& o, std::string_view, const std::string&) { o.skipExisting = true; }},
    {"out", 0, "PATH",
     "Output: one PNG (the last frame; - for standard output), a pattern such as "
     "frame-%04d.png (every frame), or a video: .mp4 or .webm at 60 frames/s, .gif at 50, encoded "
     "by the ffmpeg program (extensions in any case; others are refused); headless default "
     "crystals.png. In the window the last frame is that of --frames.",
     parseOut},
    {"progress", 0, "PERIOD",
     "Headless: progress as lines for logs on standard error, one per PERIOD of seconds (10s, "
     "0.5s) or of frames (50f), and a last one when the range is done or a signal stops it: "
     "\"progress frames=D/N fps=F elapsed_s=E left_s=L encoding=Q kept=K state=running\" (done, "
     "stopped), on a terminal too. Without it a terminal shows one line redrawn in place, and "
     "a file or pipe nothing. The variable CRYSTALS_PROGRESS=PERIOD asks for the same from a "
     "job script (the option wins; empty is unset).",
     parseProgress},
    {"events", 0, "LIST", "Key presses by frame, e.g. \"F@0,G@12,H@30\" (keys {keys}).",
     parseEvents},
    {"benchmark", 0, nullptr,
     "Render off screen as fast as possible: one warm-up frame, then --frames N timed ones "
     "(default {benchmark-frames}); print their times as one JSON object.",
     [](Options& o, std::string_view, const std::string&) { o.benchmark = true; }},
    {"effects", 0, "LIST",
     "Append effects to the post-processing chain, in order: built in ({effects}) or programs "
     "of the --assets archive; none empties the chain (the default).",
     parseEffects},
    {"effect", 0, "FILE",
     "Append a GL 3.3 fragment shader (in vec2 TexCoords; uniform sampler2D screenTexture) to "
     "the chain, compiled at run time and reloaded when the file changes. Repeatable.",
     parseEffectFile},
    {"uniform", 0, "[EFFECT:]NAME=VALUE",
     "Set an effect's own uniform: VALUE is a float or a vector, 1.5 or 0.2,0.4,1 (float, vec2 "
     "to vec4); every effect declaring NAME gets it, or with EFFECT: (a --effects name or "
     "--effect path) only that one. Int, bool, matrices and arrays are not set this way (they "
     "stay zero). Repeatable; the overlay shows them as sliders.",
     parseUniform},
    {"shader-dir", 0, "DIR",
     "Compile the engine's shaders from DIR (laid out like shaders/) instead of the built-in "
     "programs, and reload them when they change.",
     parseShaderDir},
    {"camera", 0, "X,Y,Z:DX,DY,DZ",
     "Start the camera at X,Y,Z (at most 9 from the origin) looking along DX,DY,DZ.", parseCamera},
    {"turn", 0, "DX:DY",
     "Headless: turn the camera before each frame as a mouse drag of DX:DY pixels in a window "
     "of --size turns it (the window's --script drag=DX:DY): frame K is turned K times, so "
     "pieces (--first-frame) match; the sky is then drawn anew every frame, as while a user "
     "looks around.",
     parseTurn},
    {"fov", 0, "DEG", "Vertical field of view in degrees, 0 < DEG < 180 (default {fov}).",
     parseFov},
    {"overlay", 0, nullptr,
     "Show the overlay from the start: the crystals' matrices, the camera, frame times (Tab or "
     "gamepad Y toggles it in the window; headless it is drawn into every frame).",
     [](Options& o, std::string_view, const std::string&) { o.overlay = true; }},
    {"msaa", 'a', "N", "Multisampling: 0 or 1 off (the default), else a power of two up to 64.",
     parseMsaa},
    {"fullscreen", 'f', nullptr, "Full screen on the primary monitor.", parseFullscreen},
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
     parseScriptOption},
    {"compare", 0, "EXPECTED ACTUAL",
     "Compare two PNGs, or two folders of them file by file by name (a file on one side only "
     "differs), with the golden tests' own check and tolerance: a pair matches when its PSNR "
     "(R, G, B and A) is at least --min-psnr and at most --max-differing of its pixels have a "
     "channel that differs by more than --pixel-threshold (default: {tolerance}). Prints each "
     "pair's figures (PSNR, largest channel difference, pixels over the threshold) and verdict "
     "and, when the pixels differ, the fields of what drew them that differ; another size, bit "
     "depth or a file that is not a PNG is a difference, with its reason. Exits 0 when every "
     "pair matches, 1 when any differs or is missing.",
     parseCompare},
    {"diff", 0, "DIR",
     "With --compare or --self-check: a heat map DIR/NAME.diff.png of each pair that differs: the "
     "expected "
     "picture dimmed to grey, every pixel that differs coloured by its largest channel "
     "difference (blue to cyan within --pixel-threshold, yellow to red beyond it), magenta "
     "where only one picture has pixels.",
     parseDiffDir},
    {"report", 0, "DIR",
     "With --compare or --self-check: DIR/index.html, one static page that works from file:// "
     "without a network "
     "(each pair's expected, actual and heat map, a flip and a slider between expected and "
     "actual, the figures, failures first), DIR/results.json and DIR/junit.xml (JUnit XML).",
     parseReportDir},
    {"self-check", 0, nullptr,
     "Draw the golden tests' cases on this device (--gpu; the scene, each effect, MSAA, the "
     "overlay) and compare each with its reference built into the program, with --compare's "
     "tolerance; a case that differs is drawn again stage by stage (the scene, each effect of "
     "its chain, the overlay) to name the first stage that differs. One line per case, then a "
     "verdict; exits 0 when all match, 1 otherwise. --diff and --report work here too.",
     [](Options& o, std::string_view, const std::string&) { o.selfCheck = true; }},
    {"references", 0, "DIR",
     "--self-check: read the cases and references from DIR (laid out like tests/render: "
     "golden_cases.txt, goldens/NAME.png, goldens/stages/CASE.STAGE.png) instead of the "
     "built-in ones.",
     parseReferences},
    {"list-stages", 0, nullptr,
     "--self-check: print each case's stages, their references and options, and exit.",
     [](Options& o, std::string_view, const std::string&) { o.listStages = true; }},
    {"min-psnr", 0, "DB",
     "The least PSNR of --compare and --self-check, in dB (default {min-psnr}).", parseMinPsnr},
    {"max-differing", 0, "PERCENT",
     "The largest share of pixels over --pixel-threshold, 0..100 (default "
     "{max-differing}).",
     parseMaxDiffering},
    {"pixel-threshold", 0, "N",
     "A pixel differs when one of its channels differs by more than N levels, "
     "0..255 (default {pixel-threshold}).",
     parsePixelThreshold},
};

// The shortest text that reads back as `value` ("58.3").
std::string shortest(float value) {
    std::array<char, 32> text{};
    const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
    return std::string(text.data(), result.ptr);
}

}  // namespace

const OutputTarget& Options::output() const {
    static const OutputTarget onePng{};
    return out ? *out : onePng;
}

Options parseOptions(std::span<const char* const> args) {
    Options options;
    parseWithTable(kOptions, args, options);
    checkOptionRules(options);
    checkCompareRules(options);
    return options;
}

std::string usageText() {
    const HelpPlaceholder placeholders[] = {
        {"{effects}", builtinEffectList()},
        {"{keys}", crystalKeyList()},
        {"{size}", std::to_string(kDefaultWidth) + "x" + std::to_string(kDefaultHeight)},
        {"{fov}", shortest(kDefaultFovDegrees)},
        {"{benchmark-frames}", std::to_string(kBenchmarkFrames)},
        {"{tolerance}", compare::toleranceText(compare::kGoldenTolerance)},
        {"{min-psnr}", shortest(float(compare::kGoldenTolerance.minPsnr))},
        {"{max-differing}", shortest(float(100.0 * compare::kGoldenTolerance.maxDifferingShare))},
        {"{pixel-threshold}", std::to_string(compare::kGoldenTolerance.perPixelThreshold)},
    };
    return "Usage: crystals [OPTIONS]\n"
           "  or:  crystals --compare EXPECTED ACTUAL [--diff DIR] [--report DIR] [--min-psnr DB]\n"
           "  or:  crystals --self-check [--gpu INDEX|NAME] [--report DIR]\n"
           "The crystals scene: three animated crystals in a skybox (keys " +
           crystalKeyList() +
           " animate them).\n"
           "Values go as --option VALUE or --option=VALUE.\n\nOptions:\n" +
           optionHelp(kOptions, placeholders);
}

}  // namespace crystals
