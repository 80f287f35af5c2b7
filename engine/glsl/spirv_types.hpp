// The types of a SPIR-V module as GLSL spells them ("float", "uvec3", "mat2x3", "sampler2DShadow",
// "float[4]"), for the interface readers (spirv_interface, io_mapping) and their messages.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "glsl/spirv_words.hpp"

namespace glsl::detail {

struct SpirvTypes {
    static constexpr uint64_t kCap = uint64_t{1} << 40;  // element counts saturate here

    // Type id -> its GLSL spelling: scalars, vectors, matrices ("mat3", "mat2x4": columns x
    // rows), images ("sampler2D", "isampler2DArray", "image2D") and arrays of those ("vec3[2]",
    // outer size first). Absent for structs and types GLSL has no name for.
    std::map<uint32_t, std::string> names;
    std::map<uint32_t, uint32_t> constants;                   // constant id -> its first value word
    std::map<uint32_t, uint32_t> arrayElement;                // array type -> element type
    std::map<uint32_t, uint32_t> arrayLength;                 // array type -> length constant id
    std::map<uint32_t, uint32_t> sampledImages;               // sampled image type -> image type
    std::map<uint32_t, std::vector<uint32_t>> structMembers;  // struct -> member types
    // Location slots of an interface variable of each type (GLSL's rules: a matrix one per
    // column, a 64-bit vec3 or vec4 two, an array its length times its element's).
    std::map<uint32_t, uint64_t> locationSlots;
    // Array and struct types -> their elements: an array's length times its element type's, a
    // struct's members' summed (a scalar, vector or matrix member counts 1).
    std::map<uint32_t, uint64_t> aggregateElements;
    uint64_t largestArray = 0, largestStruct = 0;

    void add(uint32_t opcode, const uint32_t* op, uint32_t wordCount);
    std::string nameOf(uint32_t type) const;  // "" when `names` has none
    uint64_t elementsOf(uint32_t type) const;
    uint64_t slotsOf(uint32_t type) const;  // 1 for a type that has none recorded

  private:
    std::map<uint32_t, uint32_t> scalarWidth;  // scalar and vector type -> bits per component
    // Image type -> its spelling without the "sampler"/"image" word: "i" + "2DArray" + "Shadow"
    struct ImageParts {
        std::string prefix, shape, shadow;
    };
    std::map<uint32_t, ImageParts> imageParts;
    void addImage(const uint32_t* op, uint32_t wordCount);
    void addArray(const uint32_t* op);
};

// A literal string operand of `count` words; throws std::runtime_error when it is unterminated.
std::string literalString(const uint32_t* words, size_t count);

// "mat4" -> "mat4x4", as glslang spells matrices in its messages; other names unchanged.
std::string glslangSpelling(const std::string& name);

}  // namespace glsl::detail
