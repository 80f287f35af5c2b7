// A program's Reflection: glslang's public reflection of the linked program says which uniforms
// it uses (as GL would report them), the mapped SPIR-V modules what they are and where.
#include "glsl/reflection.hpp"

#include <glslang/Public/ShaderLang.h>

#include <algorithm>
#include <optional>
#include <set>

#include "glsl/spirv_types.hpp"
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

std::string reflectedName(std::string name) {
    if (name.size() > 3 && name.compare(name.size() - 3, 3, "[0]") == 0)
        name.resize(name.size() - 3);
    return name;
}

namespace {

// GL's type enums for bool, bvec2, bvec3, bvec4 (glslang's reflection reports GL types): SPIR-V
// stores them as uint and uvecN.
constexpr int kGlBool = 0x8B56, kGlBoolVec4 = 0x8B59;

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

// The member `name` of the uniform block (the link gives every stage that has one the same).
const BlockMember* blockMember(const ModuleInterface& vs, const ModuleInterface& fs,
                               const std::string& name) {
    for (const ModuleInterface* m : {&vs, &fs})
        for (const UniformBlock& b : m->uniformBlocks)
            if (b.typeName == kUniformBlockName)
                for (const BlockMember& member : b.members)
                    if (member.name == name) return &member;
    return nullptr;
}

// The GLSL spelling of a member's type, for messages: "mat2x2", "double[3]".
std::string spelling(const BlockMember& m) {
    std::string name = glslangSpelling(m.type);
    if (m.arrayStride == 0) return name;
    std::string dims(1, '[');
    dims += std::to_string(m.arrayCount);
    dims += ']';
    return name.insert(std::min(name.find('['), name.size()), dims);
}

// A member of the default uniform block, its type from the SPIR-V: a bool is a uint there.
std::optional<Uniform> uniformOf(const glslang::TObjectReflection& u, const std::string& name,
                                 const BlockMember* m, const std::string& path, Errors& errors) {
    const std::string what = path + ": uniform '" + name + "': ";
    if (name.find('.') != std::string::npos) {
        errors.push_back(what + "struct uniforms are not supported");
        return {};
    }
    if (!m) {
        errors.push_back(path + ": internal error: uniform '" + name +
                         "' is not in the SPIR-V's uniform block");
        return {};
    }
    std::optional<UniformType> type = uniformTypeNamed(m->type);
    if (type && u.glDefineType >= kGlBool && u.glDefineType <= kGlBoolVec4) {
        static constexpr UniformType kBools[] = {UniformType::Bool, UniformType::BVec2,
                                                 UniformType::BVec3, UniformType::BVec4};
        type = kBools[u.glDefineType - kGlBool];
    }
    if (!type) {
        errors.push_back(what + "type " + spelling(*m) + " is not supported");
        return {};
    }
    // The stride (and so the size of an array) is the SPIR-V's (applyBlockLayout).
    const uint32_t count = m->arrayStride != 0 ? m->arrayCount : 1;
    return Uniform{name, *type, static_cast<uint32_t>(u.offset), std140Size(*type), count, 0};
}

// The samplers of a module the program uses (as glslang's reflection says: the module also
// declares those it does not), those of a stage before it (`seen`) left out.
void addSamplers(const ModuleInterface& m, const std::string& path,
                 const std::set<std::string>& used, std::set<std::string>& seen, Reflection& r,
                 Errors& errors) {
    for (const SamplerVariable& s : m.samplers) {
        if (!used.count(s.name) || !seen.insert(s.name).second) continue;
        const std::string what = path + ": sampler '" + s.name + "': ";
        if (s.isArray) {
            errors.push_back(what + "arrays of samplers are not supported");
        } else if (s.kind.empty()) {
            errors.push_back(what + "type " + s.type +
                             " is not supported (sampler2D and samplerCube are)");
        } else if (!s.hasBinding || s.set != 0 || s.binding < 1) {
            errors.push_back(path + ": internal error: sampler '" + s.name + "' got binding " +
                             (s.hasBinding ? std::to_string(s.binding) : std::string("none")));
        } else {
            const SamplerKind kind =
                s.kind == "samplerCube" ? SamplerKind::SamplerCube : SamplerKind::Sampler2D;
            r.samplers.push_back(Sampler{s.name, kind, s.binding});
        }
    }
}

bool isVertexInputType(UniformType t) {
    using T = UniformType;
    for (const T ok : {T::Float, T::Int, T::UInt, T::Vec2, T::Vec3, T::Vec4, T::IVec2, T::IVec3,
                       T::IVec4, T::UVec2, T::UVec3, T::UVec4})
        if (t == ok) return true;
    return false;
}

void addVertexInputs(const ModuleInterface& vs, const std::string& path, Reflection& r,
                     Errors& errors) {
    for (const InterfaceVariable& in : vs.inputs) {
        const std::optional<UniformType> type = uniformTypeNamed(in.type);
        if (!type || !isVertexInputType(*type)) {
            errors.push_back(path + ": vertex input '" + in.name + "': type " +
                             glslangSpelling(in.type) + " is not supported");
        } else if (!in.hasLocation) {
            errors.push_back(path + ": internal error: vertex input '" + in.name +
                             "' has no location");
        } else {
            r.vertexInputs.push_back(VertexInput{in.name, in.location, *type});
        }
    }
}

}  // namespace

Reflection reflect(const glslang::TProgram& program, const ModuleInterface& vs,
                   const ModuleInterface& fs, const StagePaths& paths) {
    Errors errors;
    Reflection r;
    const int blockIndex = defaultBlockIndex(program, paths, r, errors);
    std::set<std::string> opaque, used;  // the modules' samplers (reflected from them below)
    for (const ModuleInterface* m : {&vs, &fs})
        for (const SamplerVariable& s : m->samplers) opaque.insert(s.name);

    for (int i = 0; i < program.getNumUniformVariables(); ++i) {
        const glslang::TObjectReflection& u = program.getUniform(i);
        const std::string name = reflectedName(u.name);
        const std::string& path = pathOf(paths, u.stages);
        used.insert(name);
        if (opaque.count(name)) continue;
        if (u.index == blockIndex && blockIndex >= 0) {
            if (auto m = uniformOf(u, name, blockMember(vs, fs, name), path, errors))
                r.uniforms.push_back(std::move(*m));
        } else if (u.index < 0) {  // a member of a user block was reported with its block
            errors.push_back(path + ": uniform '" + name + "': only loose uniforms are supported");
        }
    }
    std::set<std::string> seen;
    addSamplers(vs, paths.vertex, used, seen, r, errors);
    addSamplers(fs, paths.fragment, used, seen, r, errors);
    addVertexInputs(vs, paths.vertex, r, errors);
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
