// resgen bake: one GL 3.3 program compiled to Vulkan SPIR-V plus its reflection, packed as the
// engine's built-in programs are (programs/NAME.vert.spv, programs/NAME.frag.spv,
// programs/NAME.reflect), so that `crystals --assets OUT --effects NAME` runs it without the
// compiler. The default vertex stage is the engine's shaders/post/fullscreen.vert, embedded in
// resgen at build time; --vert replaces it.
#include <optional>

#include "bake/baked_program.hpp"
#include "cli.hpp"
#include "core/command_line.hpp"
#include "fullscreen_vert.hpp"
#include "glsl/gl_dialect.hpp"
#include "glsl/program.hpp"
#include "res/archive.hpp"
#include "res/writer.hpp"

namespace resgen {
namespace {

struct BakeArguments {
    std::optional<std::string> name, frag, vert;
    std::optional<std::filesystem::path> out;
};

const crystals::OptionRow<BakeArguments> kBakeOptions[] = {
    {"name", 0, "NAME",
     "The program's name: letters, digits, '_', '-' or '.' (glslbake's rule); crystals "
     "--effects NAME runs it.",
     [](BakeArguments& b, std::string_view v, const std::string&) { b.name = v; }},
    {"frag", 0, "FILE", "The fragment shader's source.",
     [](BakeArguments& b, std::string_view v, const std::string&) { b.frag = v; }},
    {"vert", 0, "FILE", "The vertex shader's source (default: the engine's fullscreen.vert).",
     [](BakeArguments& b, std::string_view v, const std::string&) { b.vert = v; }},
    {nullptr, 'o', "OUT",
     "Write the archive to OUT (- is standard output) instead of standard output.",
     [](BakeArguments& b, std::string_view v, const std::string&) { b.out = v; }},
};

}  // namespace

std::string bakeOptionHelp() {
    return crystals::optionHelp(kBakeOptions);
}

int runBake(Args args) {
    const auto [name, frag, vert, out] = parseArguments(kBakeOptions, args);
    if (!name || !frag) throw UsageError("--name and --frag are required");
    if (const std::string problem = bake::nameProblem(*name); !problem.empty())
        throw UsageError("--name: " + problem);

    const std::string fragText = bake::readSource(*frag);
    glsl::Source vertex{std::string(kFullscreenVertPath),
                        glsl::fullscreenVertexFor(std::string(kFullscreenVertSource), fragText)};
    if (vert) vertex = {*vert, bake::readSource(*vert)};
    std::optional<bake::BakedProgram> baked;
    try {
        if (!vert) glsl::checkGlOnlyFeatures(fragText, *frag);
        baked = bake::bakeProgram(*name, vertex, {*frag, fragText});
    } catch (const glsl::CompileError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return exitData;
    }
    for (const std::string& w : baked->program.warnings) std::fprintf(stderr, "%s\n", w.c_str());
    if (const std::string problem =
            glsl::effectVertexInputProblem(baked->program.reflection, vertex.path);
        !problem.empty()) {
        std::fprintf(stderr, "%s\n", problem.c_str());
        return exitData;
    }
    res::Writer writer;
    for (const bake::BakedFile& file : baked->files)
        writer.addBytes("programs/" + file.name, file.bytes, file.origin);
    writer.archiveSize();
    writeOutput(out, [&](int fd, const std::string& label) { writer.write(fd, label); });
    return 0;
}

}  // namespace resgen
