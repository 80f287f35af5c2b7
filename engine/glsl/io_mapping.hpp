// The program-wide part of the resource layout of glsl/program.hpp, made on the two stages'
// SPIR-V. glslang's public mapIO maps each stage on its own (the mapper that resolves a program
// as a whole is not in glslang 12's public headers), so its per-stage bindings and locations are
// rewritten here: samplers numbered across the program, varyings matched by name.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace glsl::detail {

// The layout(location) qualifiers of a program, by name: what its stages declare when compiled
// without automatic locations.
struct ExplicitLocations {
    std::map<std::string, uint32_t> vertexInputs, vertexOutputs, fragmentInputs, fragmentOutputs;
};
ExplicitLocations explicitLocations(const std::vector<uint32_t>& vertexSpirv,
                                    const std::vector<uint32_t>& fragmentSpirv);

// Whether two inputs (or two outputs) of a stage share a location. glslang's per-stage mapper
// numbers the variables without a layout(location) from 0, over those with one: when they
// collide, mapLocations needs the program's ExplicitLocations.
bool locationsCollide(const std::vector<uint32_t>& vertexSpirv,
                      const std::vector<uint32_t>& fragmentSpirv);

// Every sampler (every opaque variable) the program uses (`used`: the uniforms glslang reflects)
// bound in set 0 from binding 1 up, one binding per name: the vertex stage's in declaration
// order (the order of glslang's per-stage bindings), then the fragment stage's others. Those
// named in `explicitBindings` (a layout(binding) qualifier) keep theirs, which no other takes.
// Unused ones keep glslang's binding 0. Throws std::runtime_error on a malformed module.
void mapBindings(std::vector<uint32_t>& vertexSpirv, std::vector<uint32_t>& fragmentSpirv,
                 const std::set<std::string>& used, const std::set<std::string>& explicitBindings);

// Each fragment input at the location of the vertex output of its name. With `declared`, every
// location is allocated again as a whole-program mapper would: qualified ones kept, a vertex
// output takes the location its fragment input is qualified with, the others the lowest free
// slots in declaration order. Throws std::runtime_error on a malformed module.
void mapLocations(std::vector<uint32_t>& vertexSpirv, std::vector<uint32_t>& fragmentSpirv,
                  const ExplicitLocations* declared);

}  // namespace glsl::detail
