#include "glsl/spirv_types.hpp"

#include <algorithm>
#include <stdexcept>

namespace glsl::detail {
namespace {

constexpr uint32_t kSampledStorage = 2;  // OpTypeImage's Sampled operand: a storage image

// The letter GLSL puts before "vec", "mat" or "sampler" for a component type.
std::string prefixOf(const std::string& scalar) {
    if (scalar == "double") return "d";
    if (scalar == "int") return "i";
    if (scalar == "uint") return "u";
    if (scalar == "bool") return "b";
    return "";
}

std::string scalarName(uint32_t opcode, const uint32_t* op) {
    if (opcode == kOpTypeBool) return "bool";
    const uint32_t width = op[2];
    if (opcode == kOpTypeFloat) return width == 32 ? "float" : width == 64 ? "double" : "";
    const std::string bits = width == 32 ? "" : std::to_string(width);
    if (width != 8 && width != 16 && width != 32 && width != 64) return "";
    return std::string(op[3] ? "int" : "uint") + bits + (bits.empty() ? "" : "_t");
}

}  // namespace

uint64_t SpirvTypes::elementsOf(uint32_t type) const {
    const auto found = aggregateElements.find(type);
    return found == aggregateElements.end() ? 1 : found->second;
}

uint64_t SpirvTypes::slotsOf(uint32_t type) const {
    const auto found = locationSlots.find(type);
    return found == locationSlots.end() ? 1 : found->second;
}

std::string SpirvTypes::nameOf(uint32_t type) const {
    const auto n = names.find(type);
    return n == names.end() ? std::string() : n->second;
}

void SpirvTypes::addImage(const uint32_t* op, uint32_t wordCount) {
    if (wordCount < 9) return;
    static const char* const kDims[] = {"1D", "2D", "3D", "Cube", "2DRect", "Buffer", "Input"};
    ImageParts parts;
    const auto sampled = names.find(op[2]);
    if (sampled != names.end()) parts.prefix = prefixOf(sampled->second);
    parts.shape = op[3] < std::size(kDims) ? kDims[op[3]] : "?";
    if (op[6] == 1) parts.shape += "MS";
    if (op[5] == 1) parts.shape += "Array";
    if (op[4] == 1) parts.shadow = "Shadow";
    names[op[1]] = parts.prefix + (op[7] == kSampledStorage ? "image" : "texture") + parts.shape;
    imageParts[op[1]] = std::move(parts);
}

void SpirvTypes::addArray(const uint32_t* op) {
    arrayElement[op[1]] = op[2];
    arrayLength[op[1]] = op[3];
    const auto length = constants.find(op[3]);
    const uint64_t outer = length == constants.end() ? 0 : length->second;
    const uint64_t each = elementsOf(op[2]);
    // Saturated at 2^40 (the inner count is, the outer one is below 2^32): no overflow.
    aggregateElements[op[1]] = each != 0 && outer > kCap / each ? kCap : outer * each;
    largestArray = std::max(largestArray, aggregateElements[op[1]]);
    const uint64_t slots = slotsOf(op[2]);
    locationSlots[op[1]] = slots != 0 && outer > kCap / slots ? kCap : outer * slots;
    // "float[2][3]" is an array of 2 arrays of 3: the outer size is written first.
    const std::string element = nameOf(op[2]);
    if (element.empty() || length == constants.end()) return;
    const size_t bracket = element.find('[');
    std::string dims(1, '[');  // not "[" + ...: GCC 12 warns wrongly there (-Wrestrict)
    dims += std::to_string(outer);
    dims += ']';
    names[op[1]] = bracket == std::string::npos
                       ? element + dims
                       : element.substr(0, bracket) + dims + element.substr(bracket);
}

void SpirvTypes::add(uint32_t opcode, const uint32_t* op, uint32_t wordCount) {
    if ((opcode == kOpTypeBool && wordCount >= 2) || (opcode == kOpTypeInt && wordCount >= 4) ||
        (opcode == kOpTypeFloat && wordCount >= 3)) {
        if (std::string name = scalarName(opcode, op); !name.empty()) names[op[1]] = name;
        scalarWidth[op[1]] = opcode == kOpTypeBool ? 32 : op[2];
    }
    if (opcode == kOpTypeVector && wordCount >= 4) {
        const std::string c = nameOf(op[2]);
        if (!c.empty() && c.find('_') == std::string::npos && op[3] >= 2 && op[3] <= 4)
            names[op[1]] = prefixOf(c) + "vec" + std::to_string(op[3]);
        scalarWidth[op[1]] = scalarWidth[op[2]];
        locationSlots[op[1]] = scalarWidth[op[2]] == 64 && op[3] > 2 ? 2 : 1;
    }
    if (opcode == kOpTypeMatrix && wordCount >= 4) {
        const std::string column = nameOf(op[2]);  // "vec3": 3 rows
        const size_t vec = column.find("vec");
        if (vec != std::string::npos && column.size() == vec + 4) {
            const std::string cols = std::to_string(op[3]), rows = column.substr(vec + 3);
            names[op[1]] = column.substr(0, vec) + "mat" + cols + (cols == rows ? "" : "x" + rows);
        }
        locationSlots[op[1]] = uint64_t{op[3]} * slotsOf(op[2]);
    }
    if (opcode == kOpTypeArray && wordCount >= 4) addArray(op);
    if (opcode == kOpTypeStruct && wordCount >= 2) {
        structMembers[op[1]].assign(op + 2, op + wordCount);
        uint64_t sum = 0, slots = 0;  // at most 2^16 members of at most 2^40: no overflow
        for (uint32_t i = 2; i < wordCount; ++i) {
            sum = std::min(kCap, sum + elementsOf(op[i]));
            slots = std::min(kCap, slots + slotsOf(op[i]));
        }
        aggregateElements[op[1]] = sum;
        locationSlots[op[1]] = slots;
        largestStruct = std::max(largestStruct, sum);
    }
    if (opcode == kOpConstant && wordCount >= 4) constants[op[2]] = op[3];
    if (opcode == kOpTypeImage) addImage(op, wordCount);
    if (opcode == kOpTypeSampledImage && wordCount >= 3) {
        sampledImages[op[1]] = op[2];
        if (const auto parts = imageParts.find(op[2]); parts != imageParts.end())
            names[op[1]] =
                parts->second.prefix + "sampler" + parts->second.shape + parts->second.shadow;
    }
}

std::string literalString(const uint32_t* words, size_t count) {
    std::string s;
    for (size_t i = 0; i < count; ++i) {
        for (int b = 0; b < 4; ++b) {
            const char c = static_cast<char>((words[i] >> (8 * b)) & 0xffu);
            if (c == '\0') return s;
            s.push_back(c);
        }
    }
    throw std::runtime_error("SPIR-V: unterminated literal string");
}

std::string glslangSpelling(const std::string& name) {
    const size_t mat = name.find("mat");
    if (mat == std::string::npos || mat > 1 || name.size() < mat + 4) return name;
    const size_t end = mat + 4;
    if (end < name.size() && name[end] == 'x') return name;
    return name.substr(0, end) + "x" + name.substr(mat + 3, 1) + name.substr(end);
}

}  // namespace glsl::detail
