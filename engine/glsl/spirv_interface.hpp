// A minimal SPIR-V reader: the user-defined Input and Output variables of a module.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glsl::detail {

struct InterfaceVariable {
    std::string name;  // OpName; empty when the module carries none
    bool hasLocation = false;
    uint32_t location = 0;
    std::string type;  // "float", "vec2", "mat3", "float[2]"... (spirv_types); "" for a struct
};

struct BlockMember {
    std::string name;
    uint32_t offset = 0;
    uint32_t arrayStride = 0;  // 0 when the member is not an array
    std::string type;          // of an element: "float", "uint", "mat2x3"... (spirv_types)
    uint32_t arrayCount = 1;   // 1 when the member is not an array
    bool operator==(const BlockMember&) const = default;
};

// A Uniform-storage variable whose type is a struct decorated Block.
struct UniformBlock {
    std::string typeName;
    uint32_t set = 0, binding = 0;
    std::vector<BlockMember> members;  // in member order
};

// A UniformConstant variable of an image type: a sampler (sampled image), a storage image, or an
// array of either.
struct SamplerVariable {
    std::string name;
    bool hasBinding = false;
    uint32_t set = 0, binding = 0;
    std::string kind;  // "sampler2D", "samplerCube"; "" for any other type
    std::string type;  // the element type as GLSL spells it: "sampler2DShadow", "image2D"...
    bool isArray = false;
    // Whether the module's code uses it: glslang also declares the samplers a stage declares
    // and never uses (at binding 0, outside the program's layout).
    bool used = false;
};

struct ModuleInterface {
    std::vector<InterfaceVariable> inputs, outputs;  // built-ins excluded
    std::vector<UniformBlock> uniformBlocks;
    std::vector<SamplerVariable> samplers;
    // Elements of the largest array and struct types: nested arrays multiplied, a struct's members
    // summed (an array of structs holding arrays counts every element of every member).
    uint64_t largestArray = 0, largestStruct = 0;
};

// Throws std::runtime_error on a malformed module.
ModuleInterface readInterface(const std::vector<uint32_t>& spirv);

}  // namespace glsl::detail
