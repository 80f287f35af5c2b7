// compileProgram: glslang's front end, then SPIR-V whose interfaces are checked, and the
// reflection completed from it.
#include <optional>
#include <string>
#include <utility>

#include "glsl/compile_log.hpp"
#include "glsl/expansion_bound.hpp"
#include "glsl/gl_compile_check.hpp"
#include "glsl/glslang_process.hpp"
#include "glsl/interface_check.hpp"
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
    result.reflection = detail::reflect(linked.program(), paths);
    result.vertexSpirv = detail::generateSpirv(linked.program(), EShLangVertex, vertex.path);
    result.fragmentSpirv = detail::generateSpirv(linked.program(), EShLangFragment, fragment.path);
    // What a driver is given must be valid and bounded, whatever the source asked for.
    for (const auto& [spirv, path] : {std::pair{&result.vertexSpirv, &vertex.path},
                                      std::pair{&result.fragmentSpirv, &fragment.path}})
        if (const std::string problem = spirvProblem(*spirv); !problem.empty())
            throw CompileError(*path + ": " + problem);
    const detail::ModuleInterface vsInterface = interfaceOf(result.vertexSpirv, paths);
    const detail::ModuleInterface fsInterface = interfaceOf(result.fragmentSpirv, paths);
    detail::checkInterfaces(vsInterface, fsInterface, paths);
    result.reflection.fragmentOutputs = static_cast<uint32_t>(fsInterface.outputs.size());
    detail::applyBlockLayout(vsInterface, fsInterface, paths, result.reflection);
    result.warnings = std::move(messages.warnings);
    return result;
}

}  // namespace glsl
