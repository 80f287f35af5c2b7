// SPIR-V as words: the opcodes, decorations and storage classes the interface readers
// (spirv_interface, io_mapping, spirv_types) look at, and the one walk over a module's
// instructions, with its header and every instruction's length checked.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>

namespace glsl::detail {

inline constexpr uint32_t kSpirvMagic = 0x07230203;
inline constexpr size_t kSpirvHeaderWords = 5;

inline constexpr uint32_t kOpName = 5;
inline constexpr uint32_t kOpMemberName = 6;
inline constexpr uint32_t kOpTypeVoid = 19;
inline constexpr uint32_t kOpTypeBool = 20;
inline constexpr uint32_t kOpTypeInt = 21;
inline constexpr uint32_t kOpTypeFloat = 22;
inline constexpr uint32_t kOpTypeVector = 23;
inline constexpr uint32_t kOpTypeMatrix = 24;
inline constexpr uint32_t kOpTypeImage = 25;
inline constexpr uint32_t kOpTypeSampledImage = 27;
inline constexpr uint32_t kOpTypeArray = 28;
inline constexpr uint32_t kOpTypeStruct = 30;
inline constexpr uint32_t kOpTypePointer = 32;
inline constexpr uint32_t kOpTypeForwardPointer = 39;
inline constexpr uint32_t kOpConstant = 43;
inline constexpr uint32_t kOpFunctionCall = 57;
inline constexpr uint32_t kOpVariable = 59;
inline constexpr uint32_t kOpLoad = 61;
inline constexpr uint32_t kOpAccessChain = 65;
inline constexpr uint32_t kOpInBoundsAccessChain = 66;
inline constexpr uint32_t kOpDecorate = 71;
inline constexpr uint32_t kOpMemberDecorate = 72;

inline constexpr uint32_t kDecorationBlock = 2;
inline constexpr uint32_t kDecorationArrayStride = 6;
inline constexpr uint32_t kDecorationBuiltIn = 11;
inline constexpr uint32_t kDecorationLocation = 30;
inline constexpr uint32_t kDecorationBinding = 33;
inline constexpr uint32_t kDecorationDescriptorSet = 34;
inline constexpr uint32_t kDecorationOffset = 35;

inline constexpr uint32_t kStorageUniformConstant = 0;
inline constexpr uint32_t kStorageInput = 1;
inline constexpr uint32_t kStorageUniform = 2;
inline constexpr uint32_t kStorageOutput = 3;

// Calls visit(at, opcode, op, wordCount) for every instruction after the header, `at` its first
// word's index and `op` that word. Throws on a bad header or a truncated instruction.
template <class Visit>
void forEachInstruction(std::span<const uint32_t> words, Visit&& visit) {
    if (words.size() < kSpirvHeaderWords || words[0] != kSpirvMagic)
        throw std::runtime_error("SPIR-V: bad header");
    for (size_t at = kSpirvHeaderWords; at < words.size();) {
        const uint32_t wordCount = words[at] >> 16, opcode = words[at] & 0xffffu;
        if (wordCount == 0 || at + wordCount > words.size())
            throw std::runtime_error("SPIR-V: truncated instruction");
        visit(at, opcode, &words[at], wordCount);
        at += wordCount;
    }
}

}  // namespace glsl::detail
