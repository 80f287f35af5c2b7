#include "glsl/linked_program.hpp"

#include <glslang/MachineIndependent/iomapper.h>
#include <glslang/Public/ResourceLimits.h>

#include <algorithm>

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
    // TGlslIoMapper resolves the program as a whole: varyings are matched by name across the
    // stages, a sampler used by both stages gets one binding. (The default TIoMapper maps each
    // stage on its own, by declaration order.)
    // It needs an explicit resolver (it dereferences it); the settings are the same in both
    // stages, so the vertex stage's intermediate serves as the reference.
    glslang::TDefaultGlslIoResolver resolver(*program_.getIntermediate(EShLangVertex));
    glslang::TGlslIoMapper ioMapper;
    const bool mapped = program_.mapIO(&resolver, &ioMapper);
    const std::string mapLog = program_.getInfoLog();  // the link's log, then mapIO's
    collectLog(std::string_view(mapLog).substr(std::min(linkLog.size(), mapLog.size())),
               paths.both(), messages);
    throwUnless(mapped && messages.errors.empty(), messages,
                paths.both() + ": mapping resources failed");
    if (!program_.buildReflection(EShReflectionDefault | EShReflectionAllBlockVariables |
                                  EShReflectionAllIOVariables))
        throw CompileError(paths.both() + ": reflection failed");
}

}  // namespace glsl::detail
