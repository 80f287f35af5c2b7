#include "glsl/linked_program.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <algorithm>

#include "glsl/reflection.hpp"
#include "glsl/std140_layout.hpp"

namespace glsl::detail {
namespace {

// GL 3.3 core source on Vulkan rules, and the resource layout of glsl/program.hpp. `text` must
// outlive the shader.
void setUp(glslang::TShader& shader, EShLanguage stage, const char* const& text) {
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
    shader.setGlobalUniformBlockName(kUniformBlockName);
    shader.setGlobalUniformSet(0);
    shader.setGlobalUniformBinding(kUniformBlockBinding);
}

constexpr EShMessages kMessages =
    static_cast<EShMessages>(EShMsgDefault | EShMsgSpvRules | EShMsgVulkanRules);

}  // namespace

LinkedProgram::LinkedProgram(const Source& vertex, const Source& fragment, const StagePaths& paths,
                             Messages& messages)
    : vertexText_(vertex.text.c_str()),
      fragmentText_(fragment.text.c_str()),
      vertexShader_(EShLangVertex),
      fragmentShader_(EShLangFragment) {
    setUp(vertexShader_, EShLangVertex, vertexText_);
    setUp(fragmentShader_, EShLangFragment, fragmentText_);

    const TBuiltInResource* resources = GetDefaultResources();
    const bool vsOk = vertexShader_.parse(resources, 330, ECoreProfile, false, false, kMessages);
    collectLog(vertexShader_.getInfoLog(), vertex.path, messages);
    const bool fsOk = fragmentShader_.parse(resources, 330, ECoreProfile, false, false, kMessages);
    collectLog(fragmentShader_.getInfoLog(), fragment.path, messages);
    throwUnless(vsOk && fsOk, messages, (vsOk ? fragment.path : vertex.path) + ": compile failed");

    program_.addShader(&vertexShader_);
    program_.addShader(&fragmentShader_);
    const bool linked = program_.link(kMessages);
    const std::string linkLog = program_.getInfoLog();
    collectLog(linkLog, paths.both(), messages);
    throwUnless(linked && messages.errors.empty(), messages, paths.both() + ": link failed");
    // Reflected before the mapping, while a binding is still the one a qualifier gave.
    if (!program_.buildReflection(EShReflectionDefault | EShReflectionAllBlockVariables |
                                  EShReflectionAllIOVariables))
        throw CompileError(paths.both() + ": reflection failed");
    for (int i = 0; i < program_.getNumUniformVariables(); ++i) {
        const std::string name = reflectedName(program_.getUniform(i).name);
        usedUniforms_.insert(name);
        if (program_.getUniform(i).getBinding() >= 0) explicitBindings_.insert(name);
    }
    // glslang's default mapper, each stage on its own: bindings in declaration order from the
    // shifts above, locations in declaration order from 0. (Its whole-program mapper,
    // TGlslIoMapper, is not public in glslang 12: io_mapping does that part on the SPIR-V.)
    const bool mapped = program_.mapIO();
    const std::string mapLog = program_.getInfoLog();  // the link's log, then mapIO's
    collectLog(std::string_view(mapLog).substr(std::min(linkLog.size(), mapLog.size())),
               paths.both(), messages);
    throwUnless(mapped && messages.errors.empty(), messages,
                paths.both() + ": mapping resources failed");
}

}  // namespace glsl::detail

namespace glsl::detail {

std::pair<std::vector<uint32_t>, std::vector<uint32_t>> qualifiedLocationsSpirv(
    const Source& vertex, const Source& fragment) {
    // On Vulkan rules glslang requires every location once automatic mapping is off; GL's rules
    // do not (the SPIR-V is generated all the same).
    const char* texts[] = {vertex.text.c_str(), fragment.text.c_str()};
    glslang::TShader shaders[] = {glslang::TShader(EShLangVertex),
                                  glslang::TShader(EShLangFragment)};
    glslang::TProgram program;  // declared after the shaders: destroyed first
    for (int i = 0; i < 2; ++i) {
        const EShLanguage stage = i == 0 ? EShLangVertex : EShLangFragment;
        shaders[i].setStrings(&texts[i], 1);
        shaders[i].setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientNone, 0);
        shaders[i].setEnvTarget(glslang::EShTargetNone, glslang::EShTargetSpv_1_0);
        if (!shaders[i].parse(GetDefaultResources(), 330, ECoreProfile, false, false,
                              EShMsgDefault))
            return {};
        program.addShader(&shaders[i]);
    }
    if (!program.link(EShMsgDefault)) return {};
    std::vector<uint32_t> spirv[2];
    for (int i = 0; i < 2; ++i) {
        glslang::SpvOptions options;
        options.disableOptimizer = true;
        glslang::GlslangToSpv(*program.getIntermediate(i == 0 ? EShLangVertex : EShLangFragment),
                              spirv[i], &options);
    }
    return {std::move(spirv[0]), std::move(spirv[1])};
}

}  // namespace glsl::detail
