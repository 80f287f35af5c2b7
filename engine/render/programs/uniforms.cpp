#include "render/programs/uniforms.hpp"

#include <cstring>
#include <string>

#include "core/error.hpp"

namespace crystals {

UniformBlock::UniformBlock(const glsl::Reflection& reflection, std::string_view program)
    : reflection_(&reflection), program_(program), data_(reflection.uniformBlockSize) {}

std::byte* UniformBlock::slot(std::string_view name, glsl::UniformType type) {
    const glsl::Uniform* u = reflection_->findUniform(name);
    if (!u) return nullptr;
    if (u->type != type)
        throw Error("program " + std::string(program_) + ": uniform " + std::string(name) +
                    " is a " + std::string(glsl::uniformTypeName(u->type)) + ", set as a " +
                    std::string(glsl::uniformTypeName(type)));
    return data_.data() + u->offset;
}

#define CRYSTALS_SET_PLAIN(T, TYPE)                         \
    bool UniformBlock::set(std::string_view name, T v) {    \
        std::byte* p = slot(name, glsl::UniformType::TYPE); \
        if (p) std::memcpy(p, &v, sizeof v);                \
        return p != nullptr;                                \
    }
CRYSTALS_SET_PLAIN(float, Float)
CRYSTALS_SET_PLAIN(int, Int)
CRYSTALS_SET_PLAIN(glm::vec2, Vec2)
CRYSTALS_SET_PLAIN(glm::vec3, Vec3)
CRYSTALS_SET_PLAIN(glm::vec4, Vec4)
CRYSTALS_SET_PLAIN(const glm::mat4&, Mat4)
#undef CRYSTALS_SET_PLAIN

bool UniformBlock::set(std::string_view name, const glm::mat3& v) {
    std::byte* p = slot(name, glsl::UniformType::Mat3);
    // std140: each column of a mat3 takes a vec4 slot.
    if (p)
        for (int c = 0; c < 3; ++c) std::memcpy(p + 16 * c, &v[c], sizeof(glm::vec3));
    return p != nullptr;
}

}  // namespace crystals
