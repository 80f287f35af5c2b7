// GLSL (OpenGL 3.3 core dialect) to Vulkan SPIR-V, with a GL-like reflection.
//
// A program is a vertex and a fragment shader written as for OpenGL 3.3: loose `uniform`s,
// loose samplers, no set/binding qualifiers, varyings matched by name. compileProgram parses each
// stage as OpenGL would first (GL's errors for source GL refuses), then links both stages as one
// program (glslang's relaxed Vulkan rules) and returns SPIR-V for Vulkan 1.1 with
// this resource layout, the same in both stages:
//   - descriptor set 0, binding 0: one uniform buffer holding every loose non-opaque uniform of
//     both stages (the block is named `CrystalsUniforms`, std140 layout); absent when the program
//     has no such uniform;
//   - descriptor set 0, bindings 1, 2, ...: one combined image sampler per sampler the program
//     uses (sampler2D or samplerCube; declared but unused samplers are left out), numbered in
//     declaration order, the vertex stage's first; a sampler both stages use has one binding;
//   - vertex inputs at the locations of their layout(location = N) qualifiers (or assigned in
//     declaration order when a qualifier is missing);
//   - at most one fragment output, at location 0.
// The engine finds uniforms and samplers by name through the Reflection, as it would have with
// glGetUniformLocation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace glsl {

// Every non-opaque type GLSL 3.30 has (matrices named as GLSL does: MatCxR has C columns of R
// rows, Mat2 is mat2x2).
enum class UniformType {
    Float,
    Int,
    UInt,
    Bool,
    Vec2,
    Vec3,
    Vec4,
    IVec2,
    IVec3,
    IVec4,
    Mat3,
    Mat4,
    UVec2,
    UVec3,
    UVec4,
    BVec2,
    BVec3,
    BVec4,
    Mat2,
    Mat2x3,
    Mat2x4,
    Mat3x2,
    Mat3x4,
    Mat4x2,
    Mat4x3
};

// One member of the uniform block, std140. A Bool is stored as a 32-bit unsigned integer (0 or
// 1), a BVecN as N of them. A matrix is its columns, each 16 bytes apart whatever its rows (a
// Mat3 is 48 bytes, a Mat2 32): it cannot be copied from a tightly packed float matrix
// (glm::mat3). Struct uniforms are rejected (the reflection names flat members only).
struct Uniform {
    std::string name;
    UniformType type;
    uint32_t offset;       // bytes from the start of the block
    uint32_t size;         // bytes, std140, the whole array included (arrayCount * arrayStride)
    uint32_t arrayCount;   // 1 when not an array
    uint32_t arrayStride;  // bytes between elements; 0 when not an array
    bool operator==(const Uniform&) const = default;
};

enum class SamplerKind { Sampler2D, SamplerCube };

struct Sampler {
    std::string name;
    SamplerKind kind;
    uint32_t binding;  // in descriptor set 0; >= 1
    bool operator==(const Sampler&) const = default;
};

struct VertexInput {
    std::string name;
    uint32_t location;
    UniformType type;  // Float, Int, UInt, vectors; never Bool
    bool operator==(const VertexInput&) const = default;
};

struct Reflection {
    uint32_t uniformBlockBinding = 0;
    uint32_t uniformBlockSize = 0;  // 0 when the program has no loose uniforms; a multiple of 16
    std::vector<Uniform> uniforms;  // every member of the block, in block order (offsets rising)
    std::vector<Sampler> samplers;  // the samplers the program uses, by binding
    std::vector<VertexInput> vertexInputs;  // every declared vertex input, by location
    uint32_t fragmentOutputs = 0;           // 0 or 1
    const Uniform* findUniform(std::string_view name) const;
    const Sampler* findSampler(std::string_view name) const;
    bool operator==(const Reflection&) const = default;
};

struct Program {
    std::vector<uint32_t> vertexSpirv, fragmentSpirv;
    Reflection reflection;
    std::vector<std::string> warnings;  // "path:line: message", as glslang reports them
};

struct Source {
    std::string path;  // used in messages only
    std::string text;
};

// what(): one "path:line: message" per error, separated by newlines; errors found when linking
// the two stages read "vertex-path + fragment-path: message".
class CompileError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
    explicit CompileError(const std::vector<std::string>& errors);  // one message each
};

// Thread-safe (calls are serialised); glslang's process initialisation is handled internally.
Program compileProgram(const Source& vertex, const Source& fragment);

// A line-oriented text format, version 2 (fields separated by one space, names are identifiers
// possibly followed by ".member" or "[N]"):
//   crystals-reflection 2
//   block BINDING SIZE
//   uniform NAME TYPE OFFSET SIZE ARRAY_COUNT ARRAY_STRIDE      (zero or more, block order)
//   sampler NAME KIND BINDING                                   (zero or more)
//   input NAME LOCATION TYPE                                    (zero or more)
//   outputs COUNT
//   end
// TYPE is uniformTypeName's, KIND is "sampler2D" or "samplerCube". Every line ends with '\n'.
// Version 1 (before the types from UVec2 on) is read as well: its types are version 2's first 12.
std::string serializeReflection(const Reflection& r);
// Strict: any deviation from the format above, or an inconsistent value (a uniform outside the
// block, a duplicate name or binding...), throws std::runtime_error("LABEL:LINE: message").
Reflection parseReflection(std::string_view text, std::string_view label);

// What a reflection (a .reflect read back) says that the program's SPIR-V modules do not: one
// message per disagreement ("sampler 'noise': binding 2 in the reflection, 1 in the SPIR-V"),
// empty when they agree. Checked both ways (everything a module uses is declared, everything
// declared is in a module): the uniform block (present or absent, its set, binding and size,
// each member's name, offset, type, array count and stride), each sampler's name, set, binding
// and kind (of those a module samples: glslang declares unused ones too, outside the layout), the
// vertex inputs' names, locations and types, the number of fragment outputs; and the stages' own
// interface: each fragment input written by a vertex output at its location with its type, the
// fragment output at location 0. Throws std::runtime_error on a malformed module.
std::vector<std::string> reflectionMismatches(const Reflection& r,
                                              const std::vector<uint32_t>& vertexSpirv,
                                              const std::vector<uint32_t>& fragmentSpirv);

// Bounds on a module beyond the Vulkan rules, so that a driver compiles it in bounded time and
// memory: lavapipe took minutes and gigabytes over a 1 MB shader (7 MB of SPIR-V) or a local
// array of 10^8 floats.
inline constexpr size_t kMaxSpirvWords = 256 * 1024;  // 1 MiB
// Of one array or struct type: nested arrays multiplied, a struct's members summed (an array of
// structs holding arrays counts every element).
inline constexpr uint64_t kMaxArrayElements = 65536;
// The largest shader source file the engine and resgen bake read: lavapipe's compile grows with
// the source (a 1 MB effect took minutes and gigabytes; dense straight-line code took 29 s at
// 64 KiB, 47 s at 125 KiB).
inline constexpr uint64_t kMaxSourceBytes = 32 * 1024;

// What is wrong with a module, in one message: the first error of SPIRV-Tools' validator
// (spirv-val's rules for Vulkan 1.1: ids within the bound, types, layouts...), or a limit
// above exceeded. Empty when the module is valid and within the limits. Never throws on bad
// input (the interface is only read once the validator accepted the module).
std::string spirvProblem(const std::vector<uint32_t>& spirv);

std::string_view uniformTypeName(UniformType);  // "float", "vec3", "mat4", "mat2x3"...
std::optional<UniformType> uniformTypeNamed(std::string_view name);  // its inverse
std::string_view samplerKindName(SamplerKind);                       // "sampler2D", "samplerCube"

}  // namespace glsl
