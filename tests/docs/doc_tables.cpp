#include "doc_tables.hpp"

namespace crystals::docs {
namespace {

// Window runs close after 2 frames (`--frames N` closes the window, README.md); every run is
// small. A headless size is given after --headless, a window's before the options.
constexpr std::string_view kWindowRun = "crystals --frames 2 --size 64x36 --";
constexpr std::string_view kHeadlessRun = "crystals --headless --size 64x36";

constexpr Substitution kSubstitutions[] = {
    {"README.md", "crystals --vsync on", "crystals --frames 2 --size 64x36 --vsync on",
     "a window closed after 2 frames, 64x36"},
    {"README.md", "crystals --headless", kHeadlessRun, "64x36 instead of 1280x720"},
    {"README.md", "--frames 120", "--frames 2", "a video of 2 frames instead of 120"},
    {"docs/effects.md", "crystals --", kWindowRun, "a window closed after 2 frames, 64x36"},
    {"docs/rendering.md", "crystals --headless", kHeadlessRun, "64x36 instead of 1280x720"},
    {"docs/rendering.md", "--frames 150", "--frames 2", "2 frames a piece instead of 150"},
    {"docs/rendering.md", "$((PIECE * 150))", "$((PIECE * 2))", "piece PIECE starts at 2*PIECE"},
};

// A sepia effect for the `my/sepia.frag` that docs/effects.md runs and bakes.
constexpr std::string_view kSepia = R"(#version 330 core
in vec2 TexCoords;
uniform sampler2D screenTexture;
out vec4 FragColor;

void main() {
    vec3 c = texture(screenTexture, TexCoords).rgb;
    FragColor = vec4(dot(c, vec3(0.393, 0.769, 0.189)), dot(c, vec3(0.349, 0.686, 0.168)),
                     dot(c, vec3(0.272, 0.534, 0.131)), 1.0);
}
)";

// The tint effect of --uniform's examples (tests/effects/shaders/tint.frag).
constexpr std::string_view kTint = R"(#version 330 core
uniform vec3 tint;
uniform float gain;
out vec4 FragColor;

void main() {
    FragColor = vec4(tint * gain, 1.0);
}
)";

using Source = Fixture::Source;
constexpr Fixture kFixtures[] = {
    {"README.md", "my/sepia.frag", Source::text, kSepia},
    {"docs/effects.md", "my/sepia.frag", Source::text, kSepia},
    {"docs/effects.md", "my/tint.frag", Source::text, kTint},
    {"docs/effects.md", "my/dim.frag", Source::text, kTint},
    // The effect of "Writing an effect", so that it is compiled and run as well.
    {"docs/effects.md", "a.frag", Source::documentBlock, "glsl"},
    // The CI recipe: the user's effect, and the script both CI jobs run (its first sh block).
    {"docs/ci.md", "effects/glow.frag", Source::documentBlock, "glsl"},
    {"docs/ci.md", "ci/check-frames.sh", Source::documentBlock, "sh"},
    {"docs/effects.md", "b.frag", Source::documentBlock, "glsl"},
    // `--shader-dir shaders` as from the repository's root, on a copy.
    {"docs/effects.md", "shaders", Source::sourceFolder, "shaders"},
};

constexpr NeverRun kNeverRun[] = {
    {"scripts/run", "installs packages, builds the project and runs the demo"},
    {"scripts/test", "installs packages, builds and runs the whole suite, this test included"},
    {"scripts/bench", "a benchmark: minutes of every core"},
    {"scripts/fuzz", "builds the sanitize preset and fuzzes for minutes"},
    {"scripts/regen-goldens", "rewrites the golden images in the source tree"},
    {"scripts/readme-animation", "rewrites docs/animation.gif in the source tree"},
    {"scripts/gpu-check", "builds, then runs the render tests and minutes of renders on a GPU"},
    {"scripts/lavapipe-variance", "minutes of 1280x720 renders under each lavapipe setting"},
    {"fresh-machine", "builds a whole Debian root and runs scripts/test in it"},
    {"sbatch", "needs a Slurm cluster"},
    {"kubectl", "needs a Kubernetes cluster"},
};

constexpr ExpectedCount kExpectedCounts[] = {
    {"README.md", 10, 2},          {"docs/architecture.md", 0, 0}, {"docs/ci.md", 5, 12},
    {"docs/compare.md", 16, 1},    {"docs/effects.md", 7, 0},      {"docs/fuzzing.md", 0, 0},
    {"docs/performance.md", 1, 4}, {"docs/portability.md", 4, 2},  {"docs/rendering.md", 6, 2},
    {"docs/res-format.md", 0, 0},  {"docs/sanitizers.md", 0, 0},   {"docs/usage.md", 0, 0},
    {"docs/validation.md", 0, 0},  {"docs/wayland.md", 0, 2},
};

}  // namespace

std::span<const Substitution> substitutions() {
    return kSubstitutions;
}
std::span<const Fixture> fixtures() {
    return kFixtures;
}
std::span<const NeverRun> neverRun() {
    return kNeverRun;
}
std::span<const ExpectedCount> expectedCounts() {
    return kExpectedCounts;
}
// None today. An entry names the document, the start of the command as written and what fails,
// e.g. {"docs/effects.md", "crystals --assets sepia.res", "issue 20: --assets entry names"}.
std::span<const KnownFailure> knownFailures() {
    return {};
}

std::string substitute(std::string_view document, std::string_view text, std::vector<bool>& used,
                       std::vector<std::string>& applied) {
    std::string result(text);
    used.resize(std::size(kSubstitutions), false);
    for (size_t i = 0; i < std::size(kSubstitutions); ++i) {
        const Substitution& s = kSubstitutions[i];
        if (s.document != document) continue;
        for (size_t at = result.find(s.from); at != std::string::npos;
             at = result.find(s.from, at + s.to.size())) {
            result.replace(at, s.from.size(), s.to);
            used[i] = true;
            applied.push_back(std::string(s.why));
        }
    }
    return result;
}

}  // namespace crystals::docs
