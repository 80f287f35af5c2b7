#include "render/programs/program_limits.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"

namespace crystals {
namespace {

struct Limit {
    uint32_t value;
    const char* name;  // the VkPhysicalDeviceLimits member, or the engine's constant
};

// The smallest of `limits`: the one a count must keep to.
Limit tightest(std::initializer_list<Limit> limits) {
    return *std::min_element(limits.begin(), limits.end(),
                             [](const Limit& a, const Limit& b) { return a.value < b.value; });
}

}  // namespace

void checkProgramLimits(const ProgramBinary& binary, const VkPhysicalDeviceLimits& limits) {
    const std::string where = binary.origin.empty() ? "program " + binary.name : binary.origin;
    auto beyond = [&](uint64_t count, const std::string& what, const Limit& limit) {
        if (count <= limit.value) return;
        throw Error(where + ": " + std::to_string(count) + " " + what + ", beyond the " +
                    (limit.name[0] == 'k' ? "engine's" : "device's") + " limit of " +
                    std::to_string(limit.value) + " (" + limit.name + ")");
    };
    const glsl::Reflection& r = binary.reflection;
    const uint64_t samplers = r.samplers.size();
    beyond(
        samplers, "samplers",
        tightest({{limits.maxPerStageDescriptorSamplers, "maxPerStageDescriptorSamplers"},
                  {limits.maxPerStageDescriptorSampledImages, "maxPerStageDescriptorSampledImages"},
                  {limits.maxDescriptorSetSamplers, "maxDescriptorSetSamplers"},
                  {limits.maxDescriptorSetSampledImages, "maxDescriptorSetSampledImages"}}));
    beyond(samplers + (r.uniformBlockSize > 0 ? 1 : 0),
           "descriptors (samplers and the uniform block)",
           {limits.maxPerStageResources, "maxPerStageResources"});
    beyond(r.uniformBlockSize, "bytes of uniforms",
           tightest({{limits.maxUniformBufferRange, "maxUniformBufferRange"},
                     {kMaxUniformBlockBytes, "kMaxUniformBlockBytes"}}));
    for (const glsl::Uniform& u : r.uniforms)
        if (uint64_t{u.offset} + u.size > r.uniformBlockSize)
            throw Error(where + ": uniform " + u.name + " (offset " + std::to_string(u.offset) +
                        ", size " + std::to_string(u.size) + ") ends past the uniform block (" +
                        std::to_string(r.uniformBlockSize) + " bytes)");
    if (r.uniformBlockSize > 0)
        beyond(r.uniformBlockBinding, "as the uniform block's binding",
               {kMaxBinding, "kMaxBinding"});
    for (const glsl::Sampler& s : r.samplers)
        beyond(s.binding, "as the binding of sampler " + s.name, {kMaxBinding, "kMaxBinding"});
    beyond(r.vertexInputs.size(), "vertex inputs",
           {limits.maxVertexInputAttributes, "maxVertexInputAttributes"});
    for (const glsl::VertexInput& v : r.vertexInputs)
        if (v.location >= limits.maxVertexInputAttributes)
            throw Error(where + ": vertex input " + v.name + " at location " +
                        std::to_string(v.location) + ", beyond the device's limit of " +
                        std::to_string(limits.maxVertexInputAttributes) +
                        " locations (maxVertexInputAttributes)");
    beyond(r.fragmentOutputs, "fragment outputs", {1, "kMaxFragmentOutputs"});
}

}  // namespace crystals
