#include "spirv_interface.hpp"

#include <map>
#include <set>
#include <stdexcept>

namespace glsl::detail {
namespace {

constexpr uint32_t kMagic = 0x07230203;
constexpr uint32_t kOpName = 5;
constexpr uint32_t kOpMemberName = 6;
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

}  // namespace

ModuleInterface readInterface(const std::vector<uint32_t>& spirv) {
    if (spirv.size() < 5 || spirv[0] != kMagic) throw std::runtime_error("SPIR-V: bad header");

    struct Variable {
        uint32_t id, pointerType, storage;
    };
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

    for (size_t at = 5; at < spirv.size();) {
        const uint32_t wordCount = spirv[at] >> 16;
        const uint32_t opcode = spirv[at] & 0xffffu;
        if (wordCount == 0 || at + wordCount > spirv.size())
            throw std::runtime_error("SPIR-V: truncated instruction");
        const uint32_t* op = &spirv[at];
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
                if (wordCount < 3) break;
                if (op[2] == kDecorationBuiltIn) builtIns.insert(op[1]);
                if (op[2] == kDecorationBlock) blocks.insert(op[1]);
                if (wordCount < 4) break;
                if (op[2] == kDecorationLocation) locations[op[1]] = op[3];
                if (op[2] == kDecorationArrayStride) arrayStrides[op[1]] = op[3];
                if (op[2] == kDecorationBinding) bindings[op[1]] = op[3];
                if (op[2] == kDecorationDescriptorSet) sets[op[1]] = op[3];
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
        at += wordCount;
    }

    ModuleInterface result;
    for (const Variable& v : variables) {
        if (v.storage != kStorageUniform) continue;
        const auto type = pointee.find(v.pointerType);
        if (type == pointee.end() || !blocks.count(type->second)) continue;
        const uint32_t s = type->second;
        UniformBlock block;
        if (const auto n = names.find(s); n != names.end()) block.typeName = n->second;
        if (const auto b = bindings.find(v.id); b != bindings.end()) block.binding = b->second;
        if (const auto d = sets.find(v.id); d != sets.end()) block.set = d->second;
        const std::vector<uint32_t>& memberTypes = structMembers[s];
        for (uint32_t i = 0; i < memberTypes.size(); ++i) {
            BlockMember m;
            if (const auto n = memberNames.find({s, i}); n != memberNames.end()) m.name = n->second;
            const auto offset = memberOffsets.find({s, i});
            if (offset == memberOffsets.end())
                throw std::runtime_error("SPIR-V: block member without an Offset");
            m.offset = offset->second;
            if (arrays.count(memberTypes[i])) {
                const auto stride = arrayStrides.find(memberTypes[i]);
                if (stride == arrayStrides.end())
                    throw std::runtime_error("SPIR-V: block array without an ArrayStride");
                m.arrayStride = stride->second;
            }
            block.members.push_back(std::move(m));
        }
        result.uniformBlocks.push_back(std::move(block));
    }
    for (const Variable& v : variables) {
        if (v.storage != kStorageInput && v.storage != kStorageOutput) continue;
        if (builtIns.count(v.id)) continue;
        const auto type = pointee.find(v.pointerType);
        if (type != pointee.end() && builtInStructs.count(type->second)) continue;
        InterfaceVariable iv;
        if (const auto n = names.find(v.id); n != names.end()) iv.name = n->second;
        if (const auto l = locations.find(v.id); l != locations.end()) {
            iv.hasLocation = true;
            iv.location = l->second;
        }
        (v.storage == kStorageInput ? result.inputs : result.outputs).push_back(std::move(iv));
    }
    return result;
}

}  // namespace glsl::detail
