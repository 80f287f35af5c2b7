#include "glsl/std140_layout.hpp"

#include <algorithm>

namespace glsl::detail {

uint32_t std140Size(UniformType t) {
    switch (t) {
        case UniformType::Float:
        case UniformType::Int:
        case UniformType::UInt:
        case UniformType::Bool:
            return 4;
        case UniformType::Vec2:
        case UniformType::IVec2:
        case UniformType::UVec2:
        case UniformType::BVec2:
            return 8;
        case UniformType::Vec3:
        case UniformType::IVec3:
        case UniformType::UVec3:
        case UniformType::BVec3:
            return 12;
        case UniformType::Vec4:
        case UniformType::IVec4:
        case UniformType::UVec4:
        case UniformType::BVec4:
            return 16;
        // A column-major matrix is an array of its columns, each rounded up to a vec4.
        case UniformType::Mat2:
        case UniformType::Mat2x3:
        case UniformType::Mat2x4:
            return 32;
        case UniformType::Mat3:
        case UniformType::Mat3x2:
        case UniformType::Mat3x4:
            return 48;
        case UniformType::Mat4:
        case UniformType::Mat4x2:
        case UniformType::Mat4x3:
            return 64;
    }
    return 0;
}

void applyBlockLayout(const ModuleInterface& vs, const ModuleInterface& fs, const StagePaths& paths,
                      Reflection& r) {
    std::vector<std::string> errors;
    const UniformBlock* block = nullptr;
    for (const ModuleInterface* stage : {&vs, &fs}) {
        for (const UniformBlock& b : stage->uniformBlocks) {
            if (b.typeName != kUniformBlockName) continue;
            if (b.set != 0 || b.binding != kUniformBlockBinding)
                errors.push_back(paths.both() + ": internal error: the uniform block is at set " +
                                 std::to_string(b.set) + " binding " + std::to_string(b.binding));
            if (block && block->members != b.members)
                errors.push_back(paths.both() +
                                 ": internal error: the stages declare different uniform blocks");
            block = &b;
        }
    }
    if (!errors.empty()) throw CompileError(errors);
    if (!block) {
        if (!r.uniforms.empty())
            throw CompileError(paths.both() + ": internal error: uniforms without a uniform block");
        r.uniformBlockSize = 0;
        return;
    }
    uint32_t end = 0;
    for (Uniform& u : r.uniforms) {
        const auto m = std::find_if(block->members.begin(), block->members.end(),
                                    [&](const BlockMember& bm) { return bm.name == u.name; });
        if (m == block->members.end()) {
            errors.push_back(paths.both() + ": uniform '" + u.name +
                             "': struct uniforms are not supported");
            continue;
        }
        if (m->offset != u.offset)
            errors.push_back(paths.both() + ": internal error: uniform '" + u.name +
                             "' has offset " + std::to_string(m->offset) + " in SPIR-V, " +
                             std::to_string(u.offset) + " in the reflection");
        u.offset = m->offset;
        if (m->arrayStride != 0) {
            u.arrayStride = m->arrayStride;
            u.size = u.arrayCount * u.arrayStride;
        }
        end = std::max(end, u.offset + u.size);
    }
    // A uniform no stage uses stays in the SPIR-V block but is not reflected, as GL reports no
    // location for it: setting it does nothing, and the block's size need not cover it.
    if (!errors.empty()) throw CompileError(errors);
    // std140 rounds a block up to a multiple of 16 bytes.
    r.uniformBlockSize = (end + 15u) & ~15u;
}

}  // namespace glsl::detail
