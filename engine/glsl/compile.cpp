// compileProgram: glslang's front end, then SPIR-V given the program's resource layout, its
// interfaces checked, and the reflection made from both.
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "glsl/compile_log.hpp"
#include "glsl/expansion_bound.hpp"
#include "glsl/gl_compile_check.hpp"
#include "glsl/glslang_process.hpp"
#include "glsl/interface_check.hpp"
#include "glsl/io_mapping.hpp"
#include "glsl/linked_program.hpp"
#include "glsl/program.hpp"
#include "glsl/reflection.hpp"
#include "glsl/spirv_generation.hpp"
#include "glsl/spirv_interface.hpp"
#include "glsl/std140_layout.hpp"

namespace glsl {
namespace {

using detail::StagePaths;

detail::ModuleInterface interfaceOf(const std::vector<uint32_t>& spirv, const StagePaths& paths) {
    try {
        return detail::readInterface(spirv);
    } catch (const std::runtime_error& e) {
        throw CompileError(paths.both() + ": internal error: " + e.what());
    }
}

// Before glslang sees it: its preprocessor would expand a macro bomb whatever the size.
void checkExpansion(const Source& source) {
    const std::optional<uint64_t> bound =
        detail::expandedTokenBound(source.text, detail::kMaxExpandedTokens);
    if (!bound)
        throw CompileError(source.path +
                           ": its macros are nested too deep to bound what they expand to; "
                           "refused before compiling");
    if (*bound > detail::kMaxExpandedTokens)
        throw CompileError(source.path + ": its macros may expand it beyond the limit of " +
                           std::to_string(detail::kMaxExpandedTokens) +
                           " tokens (nested #defines multiply); refused before compiling");
}

// The vertex stage's and the fragment stage's SPIR-V, with the resource layout of glsl/program.hpp.
std::pair<std::vector<uint32_t>, std::vector<uint32_t>> mappedSpirv(
    const detail::LinkedProgram& linked, const Source& vertex, const Source& fragment,
    const StagePaths& paths) {
    std::vector<uint32_t> vs = detail::generateSpirv(linked.program(), EShLangVertex, vertex.path);
    std::vector<uint32_t> fs =
        detail::generateSpirv(linked.program(), EShLangFragment, fragment.path);
    try {
        std::optional<detail::ExplicitLocations> declared;
        if (detail::locationsCollide(vs, fs)) {
            // Qualified and unqualified locations met: which are qualified is known from the
            // same sources compiled without automatic locations (if glslang refuses that, all
            // are allocated as unqualified ones: the stages still agree).
            const auto [qualifiedVs, qualifiedFs] =
                detail::qualifiedLocationsSpirv(vertex, fragment);
            declared = qualifiedVs.empty() || qualifiedFs.empty()
                           ? detail::ExplicitLocations{}
                           : detail::explicitLocations(qualifiedVs, qualifiedFs);
        }
        detail::mapBindings(vs, fs, linked.usedUniforms(), linked.explicitBindings());
        detail::mapLocations(vs, fs, declared ? &*declared : nullptr);
    } catch (const std::runtime_error& e) {
        throw CompileError(paths.both() + ": internal error: " + e.what());
    }
    return {std::move(vs), std::move(fs)};
}

}  // namespace

Program compileProgram(const Source& vertex, const Source& fragment) {
    checkExpansion(vertex);
    checkExpansion(fragment);
    const detail::GlslangLock glslang;
    const StagePaths paths{vertex.path, fragment.path};
    detail::checkCompilesForGl(vertex, fragment);
    detail::Messages messages;
    const detail::LinkedProgram linked(vertex, fragment, paths, messages);

    Program result;
    std::tie(result.vertexSpirv, result.fragmentSpirv) =
        mappedSpirv(linked, vertex, fragment, paths);
    const detail::ModuleInterface vsInterface = interfaceOf(result.vertexSpirv, paths);
    const detail::ModuleInterface fsInterface = interfaceOf(result.fragmentSpirv, paths);
    result.reflection = detail::reflect(linked.program(), vsInterface, fsInterface, paths);
    // What a driver is given must be valid and bounded, whatever the source asked for.
    for (const auto& [spirv, path] : {std::pair{&result.vertexSpirv, &vertex.path},
                                      std::pair{&result.fragmentSpirv, &fragment.path}})
        if (const std::string problem = spirvProblem(*spirv); !problem.empty())
            throw CompileError(*path + ": " + problem);
    detail::checkInterfaces(vsInterface, fsInterface, paths);
    result.reflection.fragmentOutputs = static_cast<uint32_t>(fsInterface.outputs.size());
    detail::applyBlockLayout(vsInterface, fsInterface, paths, result.reflection);
    result.warnings = std::move(messages.warnings);
    return result;
}

}  // namespace glsl
