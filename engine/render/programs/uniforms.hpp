// Uniforms set by name, as glGetUniformLocation and glUniform did: a CPU copy of a program's
// uniform block, laid out by its reflection (std140), copied to the frame's ring per draw.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "glsl/program.hpp"

namespace crystals {

class UniformBlock {
  public:
    explicit UniformBlock(const glsl::Reflection& reflection, std::string_view program);

    // Each returns false, as glUniform on location -1 did nothing, when the program has no
    // such uniform (declared but unused, or not declared); throws crystals::Error on a type
    // mismatch, naming the program, the uniform and both types.
    bool set(std::string_view name, float v);
    bool set(std::string_view name, int v);
    bool set(std::string_view name, glm::vec2 v);
    bool set(std::string_view name, glm::vec3 v);
    bool set(std::string_view name, glm::vec4 v);
    bool set(std::string_view name, const glm::mat3& v);
    bool set(std::string_view name, const glm::mat4& v);

    std::span<const std::byte> bytes() const { return data_; }

  private:
    std::byte* slot(std::string_view name, glsl::UniformType type);

    const glsl::Reflection* reflection_;
    std::string_view program_;
    std::vector<std::byte> data_;
};

}  // namespace crystals
