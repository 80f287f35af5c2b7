#include "glsl/spirv_interface.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

namespace glsl::detail {
namespace {

constexpr uint32_t kMagic = 0x07230203;
constexpr uint32_t kOpName = 5;
constexpr uint32_t kOpMemberName = 6;
constexpr uint32_t kOpTypeBool = 20;
constexpr uint32_t kOpTypeInt = 21;
constexpr uint32_t kOpTypeFloat = 22;
constexpr uint32_t kOpTypeVector = 23;
constexpr uint32_t kOpTypeMatrix = 24;
constexpr uint32_t kOpTypeImage = 25;
constexpr uint32_t kOpTypeSampledImage = 27;
constexpr uint32_t kOpConstant = 43;
constexpr uint32_t kOpTypeArray = 28;
constexpr uint32_t kOpTypeStruct = 30;
constexpr uint32_t kOpTypePointer = 32;
constexpr uint32_t kOpVariable = 59;
constexpr uint32_t kOpDecorate = 71;
constexpr uint32_t kOpMemberDecorate = 72;
constexpr uint32_t kDecorationBlock = 2;
constexpr uint32_t kDecorationArrayStride = 6;
constexpr uint32_t kDecorationBuiltIn = 11;
constexpr uint32_t kDecorationBinding = 33;
constexpr uint32_t kDecorationDescriptorSet = 34;
constexpr uint32_t kDecorationOffset = 35;
constexpr uint32_t kDecorationLocation = 30;
constexpr uint32_t kDim2D = 1;
constexpr uint32_t kDimCube = 3;
constexpr uint32_t kStorageUniformConstant = 0;
constexpr uint32_t kStorageInput = 1;
constexpr uint32_t kStorageUniform = 2;
constexpr uint32_t kStorageOutput = 3;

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

// The scalar, vector and matrix types of a module, named as GLSL names them.
struct Types {
    static constexpr uint64_t kCap = uint64_t{1} << 40;  // element counts saturate here

    std::map<uint32_t, std::string> names;       // type id -> "float", "ivec3", "mat4"...
    std::map<uint32_t, uint32_t> constants;      // constant id -> its first value word
    std::map<uint32_t, uint32_t> arrayElement;   // array type -> element type
    std::map<uint32_t, uint32_t> arrayLength;    // array type -> length constant id
    std::map<uint32_t, uint32_t> sampledImages;  // sampled image type -> image type
    std::map<uint32_t, uint32_t> imageDims;      // image type -> Dim
    // Array and struct types -> their elements: an array's length times its element type's, a
    // struct's members' summed (a scalar, vector or matrix member counts 1).
    std::map<uint32_t, uint64_t> aggregateElements;
    uint64_t largestArray = 0, largestStruct = 0;

    uint64_t elementsOf(uint32_t type) const {
        const auto found = aggregateElements.find(type);
        return found == aggregateElements.end() ? 1 : found->second;
    }

    void add(uint32_t opcode, const uint32_t* op, uint32_t wordCount) {
        if (opcode == kOpTypeBool && wordCount >= 2) names[op[1]] = "bool";
        if (opcode == kOpTypeInt && wordCount >= 4 && op[2] == 32)
            names[op[1]] = op[3] ? "int" : "uint";
        if (opcode == kOpTypeFloat && wordCount >= 3 && op[2] == 32) names[op[1]] = "float";
        if (opcode == kOpTypeVector && wordCount >= 4) {
            const auto c = names.find(op[2]);
            if (c != names.end() && op[3] >= 2 && op[3] <= 4) {
                const std::string prefix = c->second == "float"  ? ""
                                           : c->second == "int"  ? "i"
                                           : c->second == "uint" ? "u"
                                                                 : "b";
                names[op[1]] = prefix + "vec" + std::to_string(op[3]);
            }
        }
        if (opcode == kOpTypeMatrix && wordCount >= 4) {
            const auto c = names.find(op[2]);
            if (c != names.end() && c->second == "vec" + std::to_string(op[3]))
                names[op[1]] = "mat" + std::to_string(op[3]);
        }
        if (opcode == kOpTypeArray && wordCount >= 4) {
            arrayElement[op[1]] = op[2];
            arrayLength[op[1]] = op[3];
            const auto length = constants.find(op[3]);
            const uint64_t outer = length == constants.end() ? 0 : length->second;
            const uint64_t each = elementsOf(op[2]);
            // Saturated at 2^40 (the inner count is, the outer one is below 2^32): no overflow.
            aggregateElements[op[1]] = each != 0 && outer > kCap / each ? kCap : outer * each;
            largestArray = std::max(largestArray, aggregateElements[op[1]]);
        }
        if (opcode == kOpTypeStruct && wordCount >= 2) {
            uint64_t sum = 0;  // at most 2^16 members of at most 2^40: no overflow before the cap
            for (uint32_t i = 2; i < wordCount; ++i) sum = std::min(kCap, sum + elementsOf(op[i]));
            aggregateElements[op[1]] = sum;
            largestStruct = std::max(largestStruct, sum);
        }
        if (opcode == kOpConstant && wordCount >= 4) constants[op[2]] = op[3];
        if (opcode == kOpTypeSampledImage && wordCount >= 3) sampledImages[op[1]] = op[2];
        if (opcode == kOpTypeImage && wordCount >= 4) imageDims[op[1]] = op[3];
    }

    std::string nameOf(uint32_t type) const {
        const auto n = names.find(type);
        return n == names.end() ? std::string() : n->second;
    }
};

}  // namespace

namespace {

struct Variable {
    uint32_t id, pointerType, storage;
};

// What the module's debug names, decorations and type declarations say, by id.
struct ModuleFacts {
    std::map<uint32_t, std::string> names;
    std::map<uint32_t, uint32_t> locations;
    std::set<uint32_t> builtIns;           // variables decorated BuiltIn
    std::set<uint32_t> builtInStructs;     // structs with a member decorated BuiltIn
    std::map<uint32_t, uint32_t> pointee;  // pointer type -> pointed type
    std::set<uint32_t> blocks;             // structs decorated Block
    std::set<uint32_t> arrays;
    std::map<uint32_t, uint32_t> arrayStrides, bindings, sets;
    std::map<uint32_t, std::vector<uint32_t>> structMembers;           // struct -> member types
    std::map<std::pair<uint32_t, uint32_t>, std::string> memberNames;  // (struct, index)
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> memberOffsets;   // (struct, index)
    std::vector<Variable> variables;
    Types types;

    void decorate(const uint32_t* op, uint32_t wordCount) {
        if (wordCount < 3) return;
        if (op[2] == kDecorationBuiltIn) builtIns.insert(op[1]);
        if (op[2] == kDecorationBlock) blocks.insert(op[1]);
        if (wordCount < 4) return;
        if (op[2] == kDecorationLocation) locations[op[1]] = op[3];
        if (op[2] == kDecorationArrayStride) arrayStrides[op[1]] = op[3];
        if (op[2] == kDecorationBinding) bindings[op[1]] = op[3];
        if (op[2] == kDecorationDescriptorSet) sets[op[1]] = op[3];
    }

    void record(uint32_t opcode, const uint32_t* op, uint32_t wordCount) {
        types.add(opcode, op, wordCount);
        switch (opcode) {
            case kOpName:
                if (wordCount >= 3) names[op[1]] = literalString(op + 2, wordCount - 2);
                break;
            case kOpMemberName:
                if (wordCount >= 4)
                    memberNames[{op[1], op[2]}] = literalString(op + 3, wordCount - 3);
                break;
            case kOpTypeArray:
                if (wordCount >= 4) arrays.insert(op[1]);
                break;
            case kOpTypeStruct:
                if (wordCount >= 2) structMembers[op[1]].assign(op + 2, op + wordCount);
                break;
            case kOpDecorate:
                decorate(op, wordCount);
                break;
            case kOpMemberDecorate:
                if (wordCount >= 4 && op[3] == kDecorationBuiltIn) builtInStructs.insert(op[1]);
                if (wordCount >= 5 && op[3] == kDecorationOffset)
                    memberOffsets[{op[1], op[2]}] = op[4];
                break;
            case kOpTypePointer:
                if (wordCount >= 4) pointee[op[1]] = op[3];
                break;
            case kOpVariable:
                if (wordCount >= 4) variables.push_back({op[2], op[1], op[3]});
                break;
            default:
                break;
        }
    }
};

BlockMember blockMember(ModuleFacts& f, uint32_t block, uint32_t index, uint32_t type) {
    BlockMember m;
    if (const auto n = f.memberNames.find({block, index}); n != f.memberNames.end())
        m.name = n->second;
    const auto offset = f.memberOffsets.find({block, index});
    if (offset == f.memberOffsets.end())
        throw std::runtime_error("SPIR-V: block member without an Offset");
    m.offset = offset->second;
    m.type = f.types.nameOf(type);
    if (f.arrays.count(type)) {
        const auto stride = f.arrayStrides.find(type);
        if (stride == f.arrayStrides.end())
            throw std::runtime_error("SPIR-V: block array without an ArrayStride");
        m.arrayStride = stride->second;
        m.type = f.types.nameOf(f.types.arrayElement[type]);
        const auto length = f.types.constants.find(f.types.arrayLength[type]);
        m.arrayCount = length == f.types.constants.end() ? 0 : length->second;
    }
    return m;
}

std::vector<UniformBlock> uniformBlocks(ModuleFacts& f) {
    std::vector<UniformBlock> out;
    for (const Variable& v : f.variables) {
        if (v.storage != kStorageUniform) continue;
        const auto type = f.pointee.find(v.pointerType);
        if (type == f.pointee.end() || !f.blocks.count(type->second)) continue;
        const uint32_t s = type->second;
        UniformBlock block;
        if (const auto n = f.names.find(s); n != f.names.end()) block.typeName = n->second;
        if (const auto b = f.bindings.find(v.id); b != f.bindings.end()) block.binding = b->second;
        if (const auto d = f.sets.find(v.id); d != f.sets.end()) block.set = d->second;
        const std::vector<uint32_t>& memberTypes = f.structMembers[s];
        for (uint32_t i = 0; i < memberTypes.size(); ++i)
            block.members.push_back(blockMember(f, s, i, memberTypes[i]));
        out.push_back(std::move(block));
    }
    return out;
}

std::vector<SamplerVariable> samplers(ModuleFacts& f) {
    std::vector<SamplerVariable> out;
    for (const Variable& v : f.variables) {
        if (v.storage != kStorageUniformConstant) continue;
        const auto type = f.pointee.find(v.pointerType);
        if (type == f.pointee.end()) continue;
        const auto image = f.types.sampledImages.find(type->second);
        if (image == f.types.sampledImages.end()) continue;
        SamplerVariable sv;
        if (const auto n = f.names.find(v.id); n != f.names.end()) sv.name = n->second;
        if (const auto b = f.bindings.find(v.id); b != f.bindings.end()) {
            sv.hasBinding = true;
            sv.binding = b->second;
        }
        if (const auto d = f.sets.find(v.id); d != f.sets.end()) sv.set = d->second;
        const auto dim = f.types.imageDims.find(image->second);
        if (dim != f.types.imageDims.end() && dim->second == kDim2D) sv.kind = "sampler2D";
        if (dim != f.types.imageDims.end() && dim->second == kDimCube) sv.kind = "samplerCube";
        out.push_back(std::move(sv));
    }
    return out;
}

// The stage's inputs and outputs, built-ins (gl_Position, gl_PerVertex's members) left out.
void stageVariables(ModuleFacts& f, ModuleInterface& result) {
    for (const Variable& v : f.variables) {
        if (v.storage != kStorageInput && v.storage != kStorageOutput) continue;
        if (f.builtIns.count(v.id)) continue;
        const auto type = f.pointee.find(v.pointerType);
        if (type != f.pointee.end() && f.builtInStructs.count(type->second)) continue;
        InterfaceVariable iv;
        if (const auto n = f.names.find(v.id); n != f.names.end()) iv.name = n->second;
        if (const auto l = f.locations.find(v.id); l != f.locations.end()) {
            iv.hasLocation = true;
            iv.location = l->second;
        }
        if (type != f.pointee.end()) iv.type = f.types.nameOf(type->second);
        (v.storage == kStorageInput ? result.inputs : result.outputs).push_back(std::move(iv));
    }
}

}  // namespace

ModuleInterface readInterface(const std::vector<uint32_t>& spirv) {
    if (spirv.size() < 5 || spirv[0] != kMagic) throw std::runtime_error("SPIR-V: bad header");
    ModuleFacts facts;
    for (size_t at = 5; at < spirv.size();) {
        const uint32_t wordCount = spirv[at] >> 16;
        const uint32_t opcode = spirv[at] & 0xffffu;
        if (wordCount == 0 || at + wordCount > spirv.size())
            throw std::runtime_error("SPIR-V: truncated instruction");
        facts.record(opcode, &spirv[at], wordCount);
        at += wordCount;
    }
    ModuleInterface result;
    result.largestArray = facts.types.largestArray;
    result.largestStruct = facts.types.largestStruct;
    result.uniformBlocks = uniformBlocks(facts);
    result.samplers = samplers(facts);
    stageVariables(facts, result);
    return result;
}

}  // namespace glsl::detail
