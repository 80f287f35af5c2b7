#include "bake/baked_program.hpp"

#include <span>

#include "core/error.hpp"
#include "files/read.hpp"
#include "res/entry_name.hpp"

namespace bake {
namespace {

std::vector<std::byte> bytesOf(const std::vector<uint32_t>& words) {
    const auto bytes = std::as_bytes(std::span<const uint32_t>(words));
    return {bytes.begin(), bytes.end()};
}

}  // namespace

std::string readSource(const std::filesystem::path& path) {
    const std::vector<std::byte> bytes = files::readRegularFile(path, glsl::kMaxSourceBytes);
    return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

std::string nameProblem(std::string_view name) {
    return res::programNameProblem(name);
}

BakedProgram bakeProgram(std::string_view name, const glsl::Source& vertex,
                         const glsl::Source& fragment) {
    if (const std::string problem = nameProblem(name); !problem.empty())
        throw crystals::Error("program name: " + problem);
    BakedProgram baked{glsl::compileProgram(vertex, fragment), {}};
    const std::string reflection = glsl::serializeReflection(baked.program.reflection);
    const auto reflectionBytes = std::as_bytes(std::span(reflection));
    const std::string base(name);
    baked.files.push_back({base + ".vert.spv", bytesOf(baked.program.vertexSpirv), vertex.path});
    baked.files.push_back(
        {base + ".frag.spv", bytesOf(baked.program.fragmentSpirv), fragment.path});
    baked.files.push_back(
        {base + ".reflect", {reflectionBytes.begin(), reflectionBytes.end()}, fragment.path});
    return baked;
}

}  // namespace bake
