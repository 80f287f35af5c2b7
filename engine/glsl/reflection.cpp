// A program's Reflection, from glslang's reflection of the linked program.
#include "glsl/reflection.hpp"

#include <glslang/Include/Types.h>
#include <glslang/Public/ShaderLang.h>

#include <algorithm>
#include <optional>

#include "glsl/std140_layout.hpp"

namespace glsl {

const Uniform* Reflection::findUniform(std::string_view name) const {
    for (const Uniform& u : uniforms)
        if (u.name == name) return &u;
    return nullptr;
}

const Sampler* Reflection::findSampler(std::string_view name) const {
    for (const Sampler& s : samplers)
        if (s.name == name) return &s;
    return nullptr;
}

namespace detail {
namespace {

bool startsWith(std::string_view s, std::string_view prefix) {
    return s.substr(0, prefix.size()) == prefix;
}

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

// The file of the first stage in `stages`.
const std::string& pathOf(const StagePaths& paths, EShLanguageMask stages) {
    return (stages & EShLangVertexMask) ? paths.vertex : paths.fragment;
}

using Errors = std::vector<std::string>;

// The index of the default uniform block among glslang's blocks, or -1 when there is none.
int defaultBlockIndex(const glslang::TProgram& program, const StagePaths& paths, Reflection& r,
                      Errors& errors) {
    int blockIndex = -1;
    for (int i = 0; i < program.getNumUniformBlocks(); ++i) {
        const glslang::TObjectReflection& block = program.getUniformBlock(i);
        if (block.name == kUniformBlockName) {
            blockIndex = i;
            r.uniformBlockBinding = static_cast<uint32_t>(block.getBinding());
        } else {
            errors.push_back(pathOf(paths, block.stages) + ": uniform block '" + block.name +
                             "': only loose uniforms are supported");
        }
    }
    if (blockIndex >= 0 && r.uniformBlockBinding != kUniformBlockBinding)
        errors.push_back(paths.both() + ": internal error: the uniform block is at binding " +
                         std::to_string(r.uniformBlockBinding));
    return blockIndex;
}

std::optional<Sampler> samplerOf(const glslang::TObjectReflection& u, const glslang::TType& type,
                                 const std::string& name, const std::string& path, Errors& errors) {
    const glslang::TSampler& s = type.getSampler();
    std::optional<SamplerKind> kind;
    if (s.isCombined() && !s.isShadow() && !s.isArrayed() && !s.isMultiSample() &&
        s.getBasicType() == glslang::EbtFloat && !type.isArray()) {
        if (s.dim == glslang::Esd2D) kind = SamplerKind::Sampler2D;
        if (s.dim == glslang::EsdCube) kind = SamplerKind::SamplerCube;
    }
    if (type.isArray()) {
        errors.push_back(path + ": sampler '" + name + "': arrays of samplers are not supported");
        return {};
    }
    if (!kind) {
        errors.push_back(path + ": sampler '" + name + "': type " + typeName(type) +
                         " is not supported (sampler2D and samplerCube are)");
        return {};
    }
    const int binding = u.getBinding();
    if (binding < 1) {
        errors.push_back(path + ": internal error: sampler '" + name + "' got binding " +
                         std::to_string(binding));
        return {};
    }
    return Sampler{name, *kind, static_cast<uint32_t>(binding)};
}

// A member of the default uniform block.
std::optional<Uniform> uniformOf(const glslang::TObjectReflection& u, const glslang::TType& type,
                                 const std::string& name, const std::string& path, Errors& errors) {
    if (name.find('.') != std::string::npos) {
        errors.push_back(path + ": uniform '" + name + "': struct uniforms are not supported");
        return {};
    }
    const std::optional<UniformType> vt = valueType(type);
    if (!vt || type.isArrayOfArrays()) {
        errors.push_back(path + ": uniform '" + name + "': type " + typeName(type) +
                         " is not supported");
        return {};
    }
    Uniform out{name, *vt, static_cast<uint32_t>(u.offset), std140Size(*vt), 1, 0};
    if (type.isArray()) {
        if (type.isUnsizedArray()) {
            errors.push_back(path + ": uniform '" + name + "': unsized arrays are not supported");
            return {};
        }
        // The stride is taken from the SPIR-V (applyBlockLayout): glslang's reflection reports 4
        // for a float array where std140 (and the module) has 16.
        out.arrayCount = static_cast<uint32_t>(type.getOuterArraySize());
    }
    return out;
}

std::optional<VertexInput> vertexInputOf(const glslang::TObjectReflection& in,
                                         const glslang::TType& type, const std::string& path,
                                         Errors& errors) {
    const std::optional<UniformType> vt = valueType(type);
    if (!vt || type.isMatrix() || type.isArray() || *vt == UniformType::Bool) {
        errors.push_back(path + ": vertex input '" + in.name + "': type " + typeName(type) +
                         " is not supported");
        return {};
    }
    if (!type.getQualifier().hasLocation()) {
        errors.push_back(path + ": internal error: vertex input '" + in.name + "' has no location");
        return {};
    }
    return VertexInput{in.name, type.getQualifier().layoutLocation, *vt};
}

}  // namespace

Reflection reflect(const glslang::TProgram& program, const StagePaths& paths) {
    Errors errors;
    Reflection r;
    const int blockIndex = defaultBlockIndex(program, paths, r, errors);

    for (int i = 0; i < program.getNumUniformVariables(); ++i) {
        const glslang::TObjectReflection& u = program.getUniform(i);
        const glslang::TType* type = u.getType();
        if (!type) continue;
        const std::string name = baseName(u.name);
        const std::string& path = pathOf(paths, u.stages);
        if (type->getBasicType() == glslang::EbtSampler) {
            if (auto s = samplerOf(u, *type, name, path, errors))
                r.samplers.push_back(std::move(*s));
        } else if (u.index == blockIndex && blockIndex >= 0) {
            if (auto m = uniformOf(u, *type, name, path, errors))
                r.uniforms.push_back(std::move(*m));
        } else if (u.index < 0) {  // a member of a user block was reported with its block
            errors.push_back(path + ": uniform '" + name + "': only loose uniforms are supported");
        }
    }

    for (int i = 0; i < program.getNumPipeInputs(); ++i) {
        const glslang::TObjectReflection& in = program.getPipeInput(i);
        const glslang::TType* type = in.getType();
        if (!type || type->isBuiltIn() || startsWith(in.name, "gl_")) continue;
        if (auto v = vertexInputOf(in, *type, paths.vertex, errors))
            r.vertexInputs.push_back(std::move(*v));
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

}  // namespace detail
}  // namespace glsl
