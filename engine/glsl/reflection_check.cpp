// A reflection against the interface its SPIR-V modules declare (reflectionMismatches).
#include <algorithm>
#include <map>
#include <set>

#include "glsl/program.hpp"
#include "glsl/spirv_interface.hpp"

namespace glsl {
namespace {

using detail::BlockMember;
using detail::ModuleInterface;
using detail::SamplerVariable;

std::string str(uint32_t v) {
    return std::to_string(v);
}

// The std140 size of a member (a scalar, vector, matrix or an array), from its SPIR-V type: a
// matrix "matC" or "matCxR" is C columns 16 bytes apart.
uint32_t memberSize(const BlockMember& m) {
    if (m.arrayStride != 0) return m.arrayCount * m.arrayStride;
    if (m.type.rfind("mat", 0) == 0 && m.type.size() >= 4)
        return 16u * static_cast<uint32_t>(m.type[3] - '0');
    const size_t vec = m.type.find("vec");
    if (vec != std::string::npos && m.type.size() == vec + 4)
        return 4u * static_cast<uint32_t>(m.type[vec + 3] - '0');
    return 4;
}

// A Bool uniform is a uint in SPIR-V, a BVecN a uvecN.
std::string spirvTypeOf(UniformType t) {
    const std::string name(uniformTypeName(t));
    if (name == "bool") return "uint";
    if (name.rfind("bvec", 0) != 0) return name;
    std::string unsignedName = name;
    unsignedName[0] = 'u';
    return unsignedName;
}

using Blocks = std::vector<const detail::UniformBlock*>;

// The block the reflection describes is the one every stage that uses uniforms declares.
bool checkBlockPresence(const Reflection& r, const ModuleInterface& vs, const ModuleInterface& fs,
                        const Blocks& blocks, std::vector<std::string>& out) {
    for (const auto& [stage, m] : {std::pair{"vertex", &vs}, std::pair{"fragment", &fs}})
        if (m->uniformBlocks.size() > 1)
            out.push_back("uniform block: the " + std::string(stage) + " SPIR-V declares " +
                          str(static_cast<uint32_t>(m->uniformBlocks.size())) +
                          " uniform blocks; the reflection describes one");
    if (blocks.empty()) {
        if (r.uniformBlockSize != 0)
            out.push_back("uniform block: the reflection declares one of " +
                          str(r.uniformBlockSize) + " bytes, the SPIR-V none");
        return false;
    }
    if (r.uniformBlockSize == 0) {
        std::string members;
        for (const BlockMember& m : blocks.front()->members)
            members += (members.empty() ? "" : ", ") + m.name;
        out.push_back("uniform block: the SPIR-V uses one (set " + str(blocks.front()->set) +
                      " binding " + str(blocks.front()->binding) + ", members " + members +
                      "), the reflection declares none");
        return false;
    }
    for (const auto* b : blocks)
        if (b->set != 0 || b->binding != r.uniformBlockBinding) {
            out.push_back("uniform block: binding " + str(r.uniformBlockBinding) +
                          " in the reflection, set " + str(b->set) + " binding " + str(b->binding) +
                          " in the SPIR-V");
            break;
        }
    return true;
}

void checkMember(const Uniform& u, const BlockMember& m, std::vector<std::string>& out) {
    const std::string what = "uniform '" + u.name + "': ";
    if (m.offset != u.offset)
        out.push_back(what + "offset " + str(u.offset) + " in the reflection, " + str(m.offset) +
                      " in the SPIR-V");
    if (m.type != spirvTypeOf(u.type))
        out.push_back(what + "type " + std::string(uniformTypeName(u.type)) +
                      " in the reflection, " + (m.type.empty() ? "another" : m.type) +
                      " in the SPIR-V");
    const uint32_t count = m.arrayStride != 0 ? m.arrayCount : 1;
    if (count != u.arrayCount || m.arrayStride != u.arrayStride)
        out.push_back(what + "array count " + str(u.arrayCount) + " stride " + str(u.arrayStride) +
                      " in the reflection, count " + str(count) + " stride " + str(m.arrayStride) +
                      " in the SPIR-V");
}

// Both ways: each uniform of the reflection is a member of the SPIR-V's block with its layout,
// each member of a SPIR-V block is a uniform of the reflection, and the size is the members'.
void checkBlock(const Reflection& r, const ModuleInterface& vs, const ModuleInterface& fs,
                std::vector<std::string>& out) {
    Blocks blocks;
    for (const ModuleInterface* m : {&vs, &fs})
        for (const auto& b : m->uniformBlocks) blocks.push_back(&b);
    if (!checkBlockPresence(r, vs, fs, blocks, out)) return;
    for (const Uniform& u : r.uniforms) {
        const BlockMember* found = nullptr;
        for (const auto* b : blocks) {
            const auto m = std::find_if(b->members.begin(), b->members.end(),
                                        [&](const BlockMember& bm) { return bm.name == u.name; });
            if (m != b->members.end()) found = &*m;
        }
        if (found)
            checkMember(u, *found, out);
        else
            out.push_back("uniform '" + u.name + "': not in the SPIR-V's uniform block");
    }
    uint32_t end = 0;
    std::set<std::string> reported;
    for (const auto* b : blocks)
        for (const BlockMember& m : b->members) {
            end = std::max(end, m.offset + memberSize(m));
            if (!r.findUniform(m.name) && reported.insert(m.name).second)
                out.push_back("uniform '" + m.name + "': in the SPIR-V's uniform block (offset " +
                              str(m.offset) + "), not in the reflection");
        }
    const uint32_t size = (end + 15u) & ~15u;
    if (size != r.uniformBlockSize)
        out.push_back("uniform block: size " + str(r.uniformBlockSize) + " in the reflection, " +
                      str(size) + " from the SPIR-V's members");
}

void checkSamplers(const Reflection& r, const ModuleInterface& vs, const ModuleInterface& fs,
                   std::vector<std::string>& out) {
    std::map<std::string, const SamplerVariable*> declared;
    for (const ModuleInterface* m : {&vs, &fs})
        for (const SamplerVariable& s : m->samplers) {
            if (!s.used) continue;  // declared, never sampled: no descriptor is read for it
            const auto [at, added] = declared.emplace(s.name, &s);
            if (!added && (at->second->binding != s.binding || at->second->set != s.set))
                out.push_back("sampler '" + s.name + "': binding " + str(at->second->binding) +
                              " in the vertex SPIR-V, " + str(s.binding) + " in the fragment's");
        }
    for (const Sampler& s : r.samplers) {
        const auto d = declared.find(s.name);
        const std::string what = "sampler '" + s.name + "': ";
        if (d == declared.end()) {
            out.push_back(what + "in the reflection, not in the SPIR-V");
            continue;
        }
        const SamplerVariable& v = *d->second;
        if (!v.hasBinding || v.set != 0 || v.binding != s.binding)
            out.push_back(what + "binding " + str(s.binding) + " in the reflection, " +
                          (v.hasBinding ? "set " + str(v.set) + " binding " + str(v.binding)
                                        : std::string("no binding")) +
                          " in the SPIR-V");
        if (v.kind != samplerKindName(s.kind))
            out.push_back(what + std::string(samplerKindName(s.kind)) + " in the reflection, " +
                          (v.kind.empty() ? "another kind" : v.kind) + " in the SPIR-V");
    }
    for (const auto& [name, v] : declared)
        if (!r.findSampler(name))
            out.push_back(
                "sampler '" + name + "': in the SPIR-V (" +
                (v->hasBinding ? "binding " + str(v->binding) : std::string("no binding")) +
                "), not in the reflection");
}

void checkVertexInputs(const Reflection& r, const ModuleInterface& vs,
                       std::vector<std::string>& out) {
    for (const VertexInput& in : r.vertexInputs) {
        const auto v = std::find_if(vs.inputs.begin(), vs.inputs.end(),
                                    [&](const auto& i) { return i.name == in.name; });
        if (v == vs.inputs.end())
            out.push_back("vertex input '" + in.name + "': in the reflection, not in the SPIR-V");
        else if (!v->hasLocation || v->location != in.location)
            out.push_back("vertex input '" + in.name + "': location " + str(in.location) +
                          " in the reflection, " +
                          (v->hasLocation ? str(v->location) : std::string("none")) +
                          " in the SPIR-V");
        else if (v->type != uniformTypeName(in.type))
            out.push_back("vertex input '" + in.name + "': type " +
                          std::string(uniformTypeName(in.type)) + " in the reflection, " +
                          (v->type.empty() ? "another" : v->type) + " in the SPIR-V");
    }
    for (const auto& v : vs.inputs)
        if (std::none_of(r.vertexInputs.begin(), r.vertexInputs.end(),
                         [&](const VertexInput& in) { return in.name == v.name; }))
            out.push_back("vertex input '" + v.name + "': in the SPIR-V, not in the reflection");
}

// The stages' own interface, which no reflection line states: each fragment input is written
// by the vertex stage at its location with its type (else it reads undefined values), and
// the one fragment output is at location 0, the chain's colour target.
void checkStageInterface(const ModuleInterface& vs, const ModuleInterface& fs,
                         std::vector<std::string>& out) {
    for (const auto& in : fs.inputs) {
        const auto w = std::find_if(vs.outputs.begin(), vs.outputs.end(), [&](const auto& o) {
            return o.hasLocation && in.hasLocation && o.location == in.location;
        });
        const std::string what = "fragment input '" + in.name + "' (" +
                                 (in.type.empty() ? "another type" : in.type) + ", location " +
                                 (in.hasLocation ? str(in.location) : std::string("none")) + "): ";
        if (w == vs.outputs.end())
            out.push_back(what + "no vertex output writes it");
        else if (w->type != in.type)
            out.push_back(what + "the vertex output there is '" + w->name + "' (" +
                          (w->type.empty() ? "another type" : w->type) + ")");
    }
    for (const auto& o : fs.outputs)
        if (!o.hasLocation || o.location != 0)
            out.push_back("fragment output '" + o.name + "': location " +
                          (o.hasLocation ? str(o.location) : std::string("none")) +
                          " in the SPIR-V; the engine's colour target is at 0");
}

}  // namespace

std::vector<std::string> reflectionMismatches(const Reflection& r,
                                              const std::vector<uint32_t>& vertexSpirv,
                                              const std::vector<uint32_t>& fragmentSpirv) {
    const ModuleInterface vs = detail::readInterface(vertexSpirv);
    const ModuleInterface fs = detail::readInterface(fragmentSpirv);
    std::vector<std::string> out;
    checkBlock(r, vs, fs, out);
    checkSamplers(r, vs, fs, out);
    checkVertexInputs(r, vs, out);
    checkStageInterface(vs, fs, out);
    if (fs.outputs.size() != r.fragmentOutputs)
        out.push_back("fragment outputs: " + str(r.fragmentOutputs) + " in the reflection, " +
                      str(static_cast<uint32_t>(fs.outputs.size())) + " in the SPIR-V");
    return out;
}

}  // namespace glsl
