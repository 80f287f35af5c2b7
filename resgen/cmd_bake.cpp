// resgen bake: one GL 3.3 program compiled to Vulkan SPIR-V plus its reflection, packed as the
// engine's built-in programs are (programs/NAME.vert.spv, programs/NAME.frag.spv,
// programs/NAME.reflect), so that `crystals --assets OUT --effects NAME` runs it without the
// compiler. The default vertex stage is the engine's shaders/post/fullscreen.vert, embedded in
// resgen at build time; --vert replaces it.
#include <optional>

#include "cli.hpp"
#include "files/read.hpp"
#include "fullscreen_vert.hpp"
#include "glsl/gl_dialect.hpp"
#include "glsl/program.hpp"
#include "res/archive.hpp"
#include "res/writer.hpp"

namespace resgen {
namespace {

// A regular file within the engine's limit on shader sources (a FIFO would block, /dev/zero
// never end).
std::string readSource(const std::filesystem::path& path) {
    const std::vector<std::byte> bytes = files::readRegularFile(path, glsl::kMaxSourceBytes);
    return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

bool validName(std::string_view name) {
    if (name.empty()) return false;
    for (char c : name)
        if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
              c == '_' || c == '-' || c == '.'))
            return false;
    return true;
}

std::span<const std::byte> bytesOf(const std::vector<uint32_t>& words) {
    return std::as_bytes(std::span<const uint32_t>(words));
}

}  // namespace

int runBake(Args args) {
    std::optional<std::string> name, frag, vert;
    std::optional<std::filesystem::path> out;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        auto value = [&]() {
            if (i + 1 >= args.size()) throw UsageError(std::string(a) + " needs a value");
            return std::string(args[++i]);
        };
        if (a == "--name")
            name = value();
        else if (a == "--frag")
            frag = value();
        else if (a == "--vert")
            vert = value();
        else if (a == "-o")
            out = value();
        else
            throw UsageError("unexpected argument " + std::string(a));
    }
    if (!name || !frag) throw UsageError("--name and --frag are required");
    if (!validName(*name))
        throw UsageError("--name: expected letters, digits, '_', '-' or '.', got \"" + *name +
                         "\"");

    const std::string fragText = readSource(*frag);
    glsl::Source vertex{std::string(kFullscreenVertPath),
                        glsl::fullscreenVertexFor(std::string(kFullscreenVertSource), fragText)};
    if (vert) vertex = {*vert, readSource(*vert)};
    glsl::Program program;
    try {
        if (!vert) glsl::checkGlOnlyFeatures(fragText, *frag);
        program = glsl::compileProgram(vertex, {*frag, fragText});
    } catch (const glsl::CompileError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return exitData;
    }
    for (const std::string& w : program.warnings) std::fprintf(stderr, "%s\n", w.c_str());
    const std::string reflection = glsl::serializeReflection(program.reflection);

    const std::string base = "programs/" + *name;
    res::Writer writer;
    writer.addBytes(base + ".vert.spv", bytesOf(program.vertexSpirv), vertex.path);
    writer.addBytes(base + ".frag.spv", bytesOf(program.fragmentSpirv), *frag);
    writer.addBytes(base + ".reflect", std::as_bytes(std::span(reflection)), *frag);
    writer.archiveSize();
    writeOutput(out, [&](int fd, const std::string& label) { writer.write(fd, label); });
    return 0;
}

}  // namespace resgen
