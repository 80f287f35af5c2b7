// compileProgram: glslang's relaxed Vulkan rules, both stages linked as one program.
#include <glslang/Include/Types.h>
#include <glslang/MachineIndependent/iomapper.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <algorithm>
#include <optional>
#include <string_view>

#include "compile_log.hpp"
#include "glsl/program.hpp"
#include "glslang_process.hpp"
#include "interface_check.hpp"
#include "reflection.hpp"
#include "spirv_generation.hpp"
#include "spirv_interface.hpp"
#include "std140_layout.hpp"

namespace glsl {

using detail::StagePaths;
namespace {

void configure(glslang::TShader& shader, EShLanguage stage, const Source& source,
               const char*& text) {
    text = source.text.c_str();
    shader.setStrings(&text, 1);
    shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientVulkan, 100);
    shader.setEnvInputVulkanRulesRelaxed();
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_1);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_3);
    shader.setAutoMapBindings(true);
    // Samplers (combined image samplers are "textures" to glslang) from binding 1 up: binding 0
    // stays the uniform block's, even in a program that has none.
    shader.setShiftBinding(glslang::EResTexture, 1);
    shader.setShiftBinding(glslang::EResSampler, 1);
    shader.setAutoMapLocations(true);
    shader.setGlobalUniformBlockName(detail::kUniformBlockName);
    shader.setGlobalUniformSet(0);
    shader.setGlobalUniformBinding(detail::kUniformBlockBinding);
}

constexpr EShMessages kMessages =
    static_cast<EShMessages>(EShMsgDefault | EShMsgSpvRules | EShMsgVulkanRules);

}  // namespace

Program compileProgram(const Source& vertex, const Source& fragment) {
    const detail::GlslangLock glslang;
    const StagePaths paths{vertex.path, fragment.path};

    glslang::TShader vs(EShLangVertex);
    glslang::TShader fs(EShLangFragment);
    const char* vsText = nullptr;
    const char* fsText = nullptr;
    configure(vs, EShLangVertex, vertex, vsText);
    configure(fs, EShLangFragment, fragment, fsText);

    const TBuiltInResource* resources = GetDefaultResources();
    detail::Messages messages;
    const bool vsOk = vs.parse(resources, 330, ECoreProfile, false, false, kMessages);
    detail::collectLog(vs.getInfoLog(), vertex.path, messages);
    const bool fsOk = fs.parse(resources, 330, ECoreProfile, false, false, kMessages);
    detail::collectLog(fs.getInfoLog(), fragment.path, messages);
    detail::throwUnless(vsOk && fsOk, messages,
                        (vsOk ? fragment.path : vertex.path) + ": compile failed");

    // The program is declared after the shaders: it must be destroyed first.
    glslang::TProgram program;
    program.addShader(&vs);
    program.addShader(&fs);
    const bool linked = program.link(kMessages);
    const std::string linkLog = program.getInfoLog();
    detail::collectLog(linkLog, paths.both(), messages);
    detail::throwUnless(linked && messages.errors.empty(), messages,
                        paths.both() + ": link failed");
    // TGlslIoMapper resolves the program as a whole: varyings are matched by name across the
    // stages, a sampler used by both stages gets one binding. (The default TIoMapper maps each
    // stage on its own, by declaration order.)
    // It needs an explicit resolver (it dereferences it); the settings are the same in both
    // stages, so the vertex stage's intermediate serves as the reference.
    glslang::TDefaultGlslIoResolver resolver(*program.getIntermediate(EShLangVertex));
    glslang::TGlslIoMapper ioMapper;
    const bool mapped = program.mapIO(&resolver, &ioMapper);
    const std::string mapLog = program.getInfoLog();  // the link's log, then mapIO's
    detail::collectLog(std::string_view(mapLog).substr(std::min(linkLog.size(), mapLog.size())),
                       paths.both(), messages);
    detail::throwUnless(mapped && messages.errors.empty(), messages,
                        paths.both() + ": mapping resources failed");
    if (!program.buildReflection(EShReflectionDefault | EShReflectionAllBlockVariables |
                                 EShReflectionAllIOVariables))
        throw CompileError(paths.both() + ": reflection failed");

    Program result;
    result.reflection = detail::reflect(program, paths);
    result.vertexSpirv = detail::generateSpirv(program, EShLangVertex, vertex.path);
    result.fragmentSpirv = detail::generateSpirv(program, EShLangFragment, fragment.path);
    detail::ModuleInterface vsInterface, fsInterface;
    try {
        vsInterface = detail::readInterface(result.vertexSpirv);
        fsInterface = detail::readInterface(result.fragmentSpirv);
    } catch (const std::runtime_error& e) {
        throw CompileError(paths.both() + ": internal error: " + e.what());
    }
    detail::checkInterfaces(vsInterface, fsInterface, paths);
    result.reflection.fragmentOutputs = static_cast<uint32_t>(fsInterface.outputs.size());
    detail::applyBlockLayout(vsInterface, fsInterface, paths, result.reflection);
    result.warnings = std::move(messages.warnings);
    return result;
}

}  // namespace glsl
