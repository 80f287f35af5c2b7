#include "glsl/spirv_interface.hpp"

#include "glsl/spirv_types.hpp"
#include "glsl/spirv_words.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

namespace glsl::detail {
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
    std::map<uint32_t, uint32_t> arrayStrides, bindings, sets;
    std::map<std::pair<uint32_t, uint32_t>, std::string> memberNames;  // (struct, index)
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> memberOffsets;   // (struct, index)
    std::vector<Variable> variables;
    std::set<uint32_t> referenced;  // ids a function's code loads, indexes or passes on
    SpirvTypes types;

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
            case kOpLoad:
            case kOpAccessChain:
            case kOpInBoundsAccessChain:
                if (wordCount >= 4) referenced.insert(op[3]);
                break;
            case kOpFunctionCall:
                for (uint32_t i = 4; i < wordCount; ++i) referenced.insert(op[i]);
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
    if (f.types.arrayElement.count(type)) {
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
        const std::vector<uint32_t>& memberTypes = f.types.structMembers[s];
        for (uint32_t i = 0; i < memberTypes.size(); ++i)
            block.members.push_back(blockMember(f, s, i, memberTypes[i]));
        out.push_back(std::move(block));
    }
    return out;
}

// Every opaque variable: sampled images, storage images, arrays of them.
std::vector<SamplerVariable> samplers(ModuleFacts& f) {
    std::vector<SamplerVariable> out;
    for (const Variable& v : f.variables) {
        if (v.storage != kStorageUniformConstant) continue;
        const auto type = f.pointee.find(v.pointerType);
        if (type == f.pointee.end()) continue;
        SamplerVariable sv;
        uint32_t element = type->second;
        for (auto a = f.types.arrayElement.find(element); a != f.types.arrayElement.end();
             a = f.types.arrayElement.find(element)) {
            sv.isArray = true;
            element = a->second;
        }
        sv.type = f.types.nameOf(element);
        if (sv.type.empty()) continue;
        if (const auto n = f.names.find(v.id); n != f.names.end()) sv.name = n->second;
        if (const auto b = f.bindings.find(v.id); b != f.bindings.end()) {
            sv.hasBinding = true;
            sv.binding = b->second;
        }
        if (const auto d = f.sets.find(v.id); d != f.sets.end()) sv.set = d->second;
        if (!sv.isArray && (sv.type == "sampler2D" || sv.type == "samplerCube")) sv.kind = sv.type;
        sv.used = f.referenced.count(v.id) != 0;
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
    ModuleFacts facts;
    forEachInstruction(spirv, [&](size_t, uint32_t opcode, const uint32_t* op, uint32_t wordCount) {
        facts.record(opcode, op, wordCount);
    });
    ModuleInterface result;
    result.largestArray = facts.types.largestArray;
    result.largestStruct = facts.types.largestStruct;
    result.uniformBlocks = uniformBlocks(facts);
    result.samplers = samplers(facts);
    stageVariables(facts, result);
    return result;
}

}  // namespace glsl::detail
