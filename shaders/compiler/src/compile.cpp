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
#include "spirv_interface.hpp"
#include "std140_layout.hpp"

namespace glsl {
namespace {

bool startsWith(std::string_view s, std::string_view prefix) {
    return s.substr(0, prefix.size()) == prefix;
}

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

std::optional<UniformType> valueType(const glslang::TType& t) {
    using glslang::TBasicType;
    const TBasicType basic = t.getBasicType();
    if (t.isMatrix()) {
        if (basic != glslang::EbtFloat || t.getMatrixCols() != t.getMatrixRows()) return {};
        if (t.getMatrixCols() == 3) return UniformType::Mat3;
        if (t.getMatrixCols() == 4) return UniformType::Mat4;
        return {};
    }
    const int n = t.getVectorSize();
    switch (basic) {
        case glslang::EbtFloat:
            if (n == 1) return UniformType::Float;
            if (n == 2) return UniformType::Vec2;
            if (n == 3) return UniformType::Vec3;
            if (n == 4) return UniformType::Vec4;
            return {};
        case glslang::EbtInt:
            if (n == 1) return UniformType::Int;
            if (n == 2) return UniformType::IVec2;
            if (n == 3) return UniformType::IVec3;
            if (n == 4) return UniformType::IVec4;
            return {};
        case glslang::EbtUint:
            return n == 1 ? std::optional(UniformType::UInt) : std::nullopt;
        case glslang::EbtBool:
            return n == 1 ? std::optional(UniformType::Bool) : std::nullopt;
        default:
            return {};
    }
}

// Reflection names arrays "a[0]": the engine looks them up as "a".
std::string baseName(std::string name) {
    if (name.size() > 3 && name.compare(name.size() - 3, 3, "[0]") == 0)
        name.resize(name.size() - 3);
    return name;
}

// The GLSL spelling of a type, for messages.
std::string typeName(const glslang::TType& type) {
    std::string name = type.getBasicType() == glslang::EbtSampler
                           ? type.getSampler().getString().c_str()
                           : type.getCompleteString(true, false, false).c_str();
    name.erase(0, name.find_first_not_of(' '));
    return name;
}

using detail::StagePaths;

// The file of the first stage in `stages`.
const std::string& pathOf(const StagePaths& paths, EShLanguageMask stages) {
    return (stages & EShLangVertexMask) ? paths.vertex : paths.fragment;
}

Reflection reflect(const glslang::TProgram& program, const StagePaths& paths) {
    std::vector<std::string> errors;
    Reflection r;

    int blockIndex = -1;
    for (int i = 0; i < program.getNumUniformBlocks(); ++i) {
        const glslang::TObjectReflection& block = program.getUniformBlock(i);
        if (block.name == detail::kUniformBlockName) {
            blockIndex = i;
            r.uniformBlockBinding = static_cast<uint32_t>(block.getBinding());
        } else {
            errors.push_back(pathOf(paths, block.stages) + ": uniform block '" + block.name +
                             "': only loose uniforms are supported");
        }
    }
    if (blockIndex >= 0 && r.uniformBlockBinding != detail::kUniformBlockBinding)
        errors.push_back(paths.both() + ": internal error: the uniform block is at binding " +
                         std::to_string(r.uniformBlockBinding));

    for (int i = 0; i < program.getNumUniformVariables(); ++i) {
        const glslang::TObjectReflection& u = program.getUniform(i);
        const glslang::TType* type = u.getType();
        if (!type) continue;
        const std::string name = baseName(u.name);
        if (type->getBasicType() == glslang::EbtSampler) {
            const glslang::TSampler& s = type->getSampler();
            std::optional<SamplerKind> kind;
            if (s.isCombined() && !s.isShadow() && !s.isArrayed() && !s.isMultiSample() &&
                s.getBasicType() == glslang::EbtFloat && !type->isArray()) {
                if (s.dim == glslang::Esd2D) kind = SamplerKind::Sampler2D;
                if (s.dim == glslang::EsdCube) kind = SamplerKind::SamplerCube;
            }
            if (type->isArray()) {
                errors.push_back(pathOf(paths, u.stages) + ": sampler '" + name +
                                 "': arrays of samplers are not supported");
                continue;
            }
            if (!kind) {
                errors.push_back(pathOf(paths, u.stages) + ": sampler '" + name + "': type " +
                                 typeName(*type) +
                                 " is not supported (sampler2D and samplerCube are)");
                continue;
            }
            const int binding = u.getBinding();
            if (binding < 1) {
                errors.push_back(pathOf(paths, u.stages) + ": internal error: sampler '" + name +
                                 "' got binding " + std::to_string(binding));
                continue;
            }
            r.samplers.push_back({name, *kind, static_cast<uint32_t>(binding)});
            continue;
        }
        if (u.index != blockIndex || blockIndex < 0) {
            if (u.index < 0)  // a member of a user block was reported with its block
                errors.push_back(pathOf(paths, u.stages) + ": uniform '" + name +
                                 "': only loose uniforms are supported");
            continue;
        }
        if (name.find('.') != std::string::npos) {
            errors.push_back(pathOf(paths, u.stages) + ": uniform '" + name +
                             "': struct uniforms are not supported");
            continue;
        }
        const std::optional<UniformType> vt = valueType(*type);
        if (!vt || type->isArrayOfArrays()) {
            errors.push_back(pathOf(paths, u.stages) + ": uniform '" + name + "': type " +
                             typeName(*type) + " is not supported");
            continue;
        }
        Uniform out{name, *vt, static_cast<uint32_t>(u.offset), detail::std140Size(*vt), 1, 0};
        if (type->isArray()) {
            if (type->isUnsizedArray()) {
                errors.push_back(pathOf(paths, u.stages) + ": uniform '" + name +
                                 "': unsized arrays are not supported");
                continue;
            }
            // The stride is taken from the SPIR-V (applyBlockLayout): glslang's reflection
            // reports 4 for a float array where std140 (and the module) has 16.
            out.arrayCount = static_cast<uint32_t>(type->getOuterArraySize());
        }
        r.uniforms.push_back(std::move(out));
    }

    for (int i = 0; i < program.getNumPipeInputs(); ++i) {
        const glslang::TObjectReflection& in = program.getPipeInput(i);
        const glslang::TType* type = in.getType();
        if (!type || type->isBuiltIn() || startsWith(in.name, "gl_")) continue;
        const std::optional<UniformType> vt = valueType(*type);
        if (!vt || type->isMatrix() || type->isArray() || *vt == UniformType::Bool) {
            errors.push_back(paths.vertex + ": vertex input '" + in.name + "': type " +
                             typeName(*type) + " is not supported");
            continue;
        }
        if (!type->getQualifier().hasLocation()) {
            errors.push_back(paths.vertex + ": internal error: vertex input '" + in.name +
                             "' has no location");
            continue;
        }
        r.vertexInputs.push_back({in.name, type->getQualifier().layoutLocation, *vt});
    }

    if (!errors.empty()) throw CompileError(errors);

    std::stable_sort(r.uniforms.begin(), r.uniforms.end(),
                     [](const Uniform& a, const Uniform& b) { return a.offset < b.offset; });
    std::stable_sort(r.samplers.begin(), r.samplers.end(),
                     [](const Sampler& a, const Sampler& b) { return a.binding < b.binding; });
    std::stable_sort(
        r.vertexInputs.begin(), r.vertexInputs.end(),
        [](const VertexInput& a, const VertexInput& b) { return a.location < b.location; });
    return r;
}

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
    result.reflection = reflect(program, paths);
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
