// compileProgram: glslang's relaxed Vulkan rules, both stages linked as one program.
#include <glslang/Include/Types.h>
#include <glslang/MachineIndependent/iomapper.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/SPIRV/Logger.h>

#include <algorithm>
#include <map>
#include <optional>
#include <string_view>

#include "compile_log.hpp"
#include "glsl/program.hpp"
#include "glslang_process.hpp"
#include "reflection.hpp"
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

std::vector<uint32_t> toSpirv(const glslang::TProgram& program, EShLanguage stage,
                              const std::string& path) {
    std::vector<uint32_t> spirv;
    spv::SpvBuildLogger logger;
    glslang::SpvOptions options;
    options.disableOptimizer = true;  // keep names and a readable module
    options.validate = false;         // the tests run spirv-val on every output
    glslang::GlslangToSpv(*program.getIntermediate(stage), spirv, &logger, &options);
    const std::string log = logger.getAllMessages();
    if (log.find("error") != std::string::npos || spirv.empty())
        throw CompileError(path + ": SPIR-V generation failed: " + log);
    return spirv;
}

// Varyings are matched by name, as a GL linker does; check the locations glslang assigned
// agree, and that every fragment input is written by the vertex shader.
void checkInterface(const detail::ModuleInterface& vs, const detail::ModuleInterface& fs,
                    const StagePaths& paths, Reflection& r) {
    std::vector<std::string> errors;
    std::map<std::string, uint32_t> written;
    for (const detail::InterfaceVariable& out : vs.outputs) {
        if (!out.hasLocation) {
            errors.push_back(paths.vertex + ": internal error: output '" + out.name +
                             "' has no location");
            continue;
        }
        written[out.name] = out.location;
    }
    for (const detail::InterfaceVariable& in : fs.inputs) {
        const auto w = written.find(in.name);
        if (w == written.end()) {
            errors.push_back(paths.both() + ": fragment input '" + in.name +
                             "' is not written by the vertex shader");
        } else if (!in.hasLocation || in.location != w->second) {
            errors.push_back(paths.both() + ": internal error: varying '" + in.name +
                             "' has different locations in the two stages");
        }
    }
    r.fragmentOutputs = static_cast<uint32_t>(fs.outputs.size());
    if (fs.outputs.size() > 1) {
        std::string names;
        for (const detail::InterfaceVariable& out : fs.outputs)
            names += (names.empty() ? "'" : ", '") + out.name + "'";
        errors.push_back(paths.fragment + ": " + std::to_string(fs.outputs.size()) +
                         " fragment outputs (" + names + "); exactly one is supported");
    } else if (fs.outputs.size() == 1 &&
               (!fs.outputs[0].hasLocation || fs.outputs[0].location != 0)) {
        errors.push_back(paths.fragment + ": fragment output '" + fs.outputs[0].name +
                         "' must be at location 0");
    }
    if (!errors.empty()) throw CompileError(errors);
}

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
    result.vertexSpirv = toSpirv(program, EShLangVertex, vertex.path);
    result.fragmentSpirv = toSpirv(program, EShLangFragment, fragment.path);
    detail::ModuleInterface vsInterface, fsInterface;
    try {
        vsInterface = detail::readInterface(result.vertexSpirv);
        fsInterface = detail::readInterface(result.fragmentSpirv);
    } catch (const std::runtime_error& e) {
        throw CompileError(paths.both() + ": internal error: " + e.what());
    }
    checkInterface(vsInterface, fsInterface, paths, result.reflection);
    detail::applyBlockLayout(vsInterface, fsInterface, paths, result.reflection);
    result.warnings = std::move(messages.warnings);
    return result;
}

}  // namespace glsl
