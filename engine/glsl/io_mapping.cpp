#include "glsl/io_mapping.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "glsl/spirv_interface.hpp"
#include "glsl/spirv_types.hpp"
#include "glsl/spirv_words.hpp"

namespace glsl::detail {
namespace {

// A module-level variable and where its decorations' values are (word indices; 0 for none).
struct Variable {
    uint32_t id = 0, storage = 0, type = 0;  // `type`: the pointed-to type
    std::string name;
    size_t location = 0, binding = 0, set = 0;
    uint64_t slots = 1;  // location slots
};

struct Module {
    std::vector<uint32_t>* words;
    std::vector<Variable> interface;  // user inputs and outputs (built-ins left out)
    std::vector<Variable> opaque;     // UniformConstant variables, in module order
    size_t firstType = 0;             // where new decorations go: before the first type

    std::vector<const Variable*> of(uint32_t storage) const {
        std::vector<const Variable*> out;
        for (const Variable& v : interface)
            if (v.storage == storage) out.push_back(&v);
        return out;
    }
    uint32_t at(size_t word) const { return (*words)[word]; }
};

struct Facts {
    std::map<uint32_t, std::string> names;
    std::map<uint32_t, std::map<uint32_t, size_t>> decorations;  // id -> decoration -> value word
    std::set<uint32_t> builtInStructs;
    std::map<uint32_t, uint32_t> pointee;
    std::vector<std::array<uint32_t, 3>> variables;  // id, pointer type, storage class
    SpirvTypes types;
};

void record(Facts& f, Module& m, size_t at, uint32_t opcode, uint32_t count) {
    const std::vector<uint32_t>& w = *m.words;
    const uint32_t* op = &w[at];
    f.types.add(opcode, op, count);
    if (opcode >= kOpTypeVoid && opcode <= kOpTypeForwardPointer && m.firstType == 0)
        m.firstType = at;
    if (opcode == kOpName && count >= 3) f.names[op[1]] = literalString(op + 2, count - 2);
    if (opcode == kOpDecorate && count >= 3) f.decorations[op[1]][op[2]] = count >= 4 ? at + 3 : 0;
    if (opcode == kOpMemberDecorate && count >= 4 && op[3] == kDecorationBuiltIn)
        f.builtInStructs.insert(op[1]);
    if (opcode == kOpTypePointer && count >= 4) f.pointee[op[1]] = op[3];
    if (opcode == kOpVariable && count >= 4) f.variables.push_back({op[2], op[1], op[3]});
}

Module parse(std::vector<uint32_t>& words) {
    Module m{&words, {}, {}, 0};
    Facts f;
    forEachInstruction(words, [&](size_t at, uint32_t opcode, const uint32_t*, uint32_t count) {
        record(f, m, at, opcode, count);
    });
    if (m.firstType == 0) throw std::runtime_error("SPIR-V: no type declarations");
    for (const auto& [id, pointer, storage] : f.variables) {
        Variable v{id, storage, f.pointee.count(pointer) ? f.pointee[pointer] : 0};
        if (const auto n = f.names.find(id); n != f.names.end()) v.name = n->second;
        const auto& d = f.decorations[id];
        auto word = [&](uint32_t decoration) {
            const auto found = d.find(decoration);
            return found == d.end() ? size_t{0} : found->second;
        };
        v.location = word(kDecorationLocation);
        v.binding = word(kDecorationBinding);
        v.set = word(kDecorationDescriptorSet);
        v.slots = f.types.slotsOf(v.type);
        if (storage == kStorageUniformConstant)
            m.opaque.push_back(std::move(v));
        else if ((storage == kStorageInput || storage == kStorageOutput) &&
                 !d.count(kDecorationBuiltIn) && !f.builtInStructs.count(v.type))
            m.interface.push_back(std::move(v));
    }
    return m;
}

using Ranges = std::vector<std::pair<uint64_t, uint64_t>>;  // [first, end) slots

bool overlaps(const Ranges& used, uint64_t first, uint64_t end) {
    return std::any_of(used.begin(), used.end(),
                       [&](const auto& r) { return first < r.second && r.first < end; });
}

// The lowest `size` slots from `base` that no range of `used` holds.
uint64_t firstFit(const Ranges& used, uint64_t base, uint64_t size) {
    uint64_t first = base;
    for (bool moved = true; moved;) {
        moved = false;
        for (const auto& r : used)
            if (first < r.second && r.first < first + size) {
                first = r.second;
                moved = true;
            }
    }
    return first;
}

// The variables in the order of the values at `word` (those without one last), module order
// kept among equals: glslang's per-stage numbers follow declaration order.
// A binding of 0 counts as none: glslang writes it for a sampler its mapper left unbound (the
// mapped ones start at 1).
std::vector<const Variable*> inNumberOrder(std::vector<const Variable*> vars,
                                           size_t Variable::*word, const Module& m) {
    auto key = [&](const Variable* v) {
        const bool none = !(v->*word) || (word == &Variable::binding && m.at(v->*word) == 0);
        return none ? uint64_t{1} << 32 : uint64_t{m.at(v->*word)};
    };
    std::stable_sort(vars.begin(), vars.end(),
                     [&](const Variable* a, const Variable* b) { return key(a) < key(b); });
    return vars;
}

void insertDecorations(Module& m, const std::vector<uint32_t>& instructions) {
    if (instructions.empty()) return;
    m.words->insert(m.words->begin() + static_cast<std::ptrdiff_t>(m.firstType),
                    instructions.begin(), instructions.end());
}

using Locations = std::map<std::string, uint32_t>;

Locations locationsOf(const Module& m, uint32_t storage) {
    Locations out;
    for (const Variable* v : m.of(storage))
        if (v->location) out[v->name] = m.at(v->location);
    return out;
}

// One interface's locations as a whole-program mapper gives them: `qualified` ones theirs, then
// in declaration order those `matched` by name theirs, the others the lowest slots free of
// `used` and of what came before.
Locations allocate(const Module& m, uint32_t storage, const Locations& qualified,
                   const Locations& matched, Ranges used) {
    Locations out;
    const std::vector<const Variable*> vars = inNumberOrder(m.of(storage), &Variable::location, m);
    for (const Variable* v : vars)
        if (const auto q = qualified.find(v->name); q != qualified.end()) {
            out[v->name] = q->second;
            used.emplace_back(q->second, q->second + v->slots);
        }
    for (const Variable* v : vars) {
        if (out.count(v->name)) continue;
        const auto found = matched.find(v->name);
        const uint64_t first = found != matched.end() ? found->second : firstFit(used, 0, v->slots);
        if (first > UINT32_MAX) throw std::runtime_error("SPIR-V: locations beyond 2^32");
        out[v->name] = static_cast<uint32_t>(first);
        used.emplace_back(first, first + v->slots);
    }
    return out;
}

void setLocations(Module& m, uint32_t storage, const Locations& locations) {
    std::vector<uint32_t> added;
    for (const Variable* v : m.of(storage)) {
        const auto l = locations.find(v->name);
        if (l == locations.end()) continue;
        if (v->location)
            (*m.words)[v->location] = l->second;
        else
            added.insert(added.end(),
                         {(4u << 16) | kOpDecorate, v->id, kDecorationLocation, l->second});
    }
    insertDecorations(m, added);
}

}  // namespace

ExplicitLocations explicitLocations(const std::vector<uint32_t>& vertexSpirv,
                                    const std::vector<uint32_t>& fragmentSpirv) {
    const ModuleInterface vs = readInterface(vertexSpirv), fs = readInterface(fragmentSpirv);
    ExplicitLocations out;
    auto add = [](const std::vector<InterfaceVariable>& vars, std::map<std::string, uint32_t>& to) {
        for (const InterfaceVariable& v : vars)
            if (v.hasLocation) to[v.name] = v.location;
    };
    add(vs.inputs, out.vertexInputs);
    add(vs.outputs, out.vertexOutputs);
    add(fs.inputs, out.fragmentInputs);
    add(fs.outputs, out.fragmentOutputs);
    return out;
}

bool locationsCollide(const std::vector<uint32_t>& vertexSpirv,
                      const std::vector<uint32_t>& fragmentSpirv) {
    std::vector<uint32_t> vsWords = vertexSpirv, fsWords = fragmentSpirv;
    for (const Module& m : {parse(vsWords), parse(fsWords)})
        for (const uint32_t storage : {kStorageInput, kStorageOutput}) {
            Ranges used;
            for (const Variable* v : m.of(storage)) {
                if (!v->location) continue;
                const uint64_t first = m.at(v->location);
                if (overlaps(used, first, first + v->slots)) return true;
                used.emplace_back(first, first + v->slots);
            }
        }
    return false;
}

void mapBindings(std::vector<uint32_t>& vertexSpirv, std::vector<uint32_t>& fragmentSpirv,
                 const std::set<std::string>& used, const std::set<std::string>& explicitBindings) {
    Module stages[] = {parse(vertexSpirv), parse(fragmentSpirv)};
    std::map<std::string, uint32_t> bindings;
    std::set<uint32_t> taken{0};  // the uniform block's
    for (const Module& m : stages)
        for (const Variable& v : m.opaque)
            if (v.binding && explicitBindings.count(v.name) &&
                bindings.emplace(v.name, m.at(v.binding)).second)
                taken.insert(m.at(v.binding));
    uint32_t next = 1;
    for (const Module& m : stages) {
        std::vector<const Variable*> vars;
        for (const Variable& v : m.opaque)
            if (used.count(v.name)) vars.push_back(&v);
        for (const Variable* v : inNumberOrder(vars, &Variable::binding, m)) {
            if (bindings.count(v->name)) continue;
            while (taken.count(next)) ++next;
            bindings[v->name] = next;
            taken.insert(next);
        }
    }
    for (Module& m : stages) {
        std::vector<uint32_t> added;
        for (const Variable& v : m.opaque) {
            const auto binding = bindings.find(v.name);
            if (binding == bindings.end()) continue;
            if (v.binding)
                (*m.words)[v.binding] = binding->second;
            else
                added.insert(added.end(),
                             {(4u << 16) | kOpDecorate, v.id, kDecorationBinding, binding->second});
            if (v.set)
                (*m.words)[v.set] = 0;
            else
                added.insert(added.end(),
                             {(4u << 16) | kOpDecorate, v.id, kDecorationDescriptorSet, 0});
        }
        insertDecorations(m, added);
    }
}

void mapLocations(std::vector<uint32_t>& vertexSpirv, std::vector<uint32_t>& fragmentSpirv,
                  const ExplicitLocations* declared) {
    Module vs = parse(vertexSpirv), fs = parse(fragmentSpirv);
    if (!declared) {
        setLocations(fs, kStorageInput, locationsOf(vs, kStorageOutput));
        return;
    }
    const ExplicitLocations& e = *declared;
    Ranges fragmentQualified;  // a vertex output leaves them to the inputs qualified with them
    for (const Variable* v : fs.of(kStorageInput))
        if (const auto q = e.fragmentInputs.find(v->name); q != e.fragmentInputs.end())
            fragmentQualified.emplace_back(q->second, q->second + v->slots);
    const Locations vsIn = allocate(vs, kStorageInput, e.vertexInputs, {}, {});
    const Locations vsOut =
        allocate(vs, kStorageOutput, e.vertexOutputs, e.fragmentInputs, fragmentQualified);
    const Locations fsIn = allocate(fs, kStorageInput, e.fragmentInputs, vsOut, {});
    const Locations fsOut = allocate(fs, kStorageOutput, e.fragmentOutputs, {}, {});
    setLocations(vs, kStorageInput, vsIn);
    setLocations(vs, kStorageOutput, vsOut);
    setLocations(fs, kStorageInput, fsIn);
    setLocations(fs, kStorageOutput, fsOut);
}

}  // namespace glsl::detail
