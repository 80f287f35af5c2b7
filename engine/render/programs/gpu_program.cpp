#include "render/programs/gpu_program.hpp"

#include <cstring>

#include "assets/asset_source.hpp"
#include "core/error.hpp"
#include "render/programs/program_limits.hpp"
#include "vk/check.hpp"
#include "vk/pipeline.hpp"

namespace crystals {
namespace {

std::vector<uint32_t> spirvWords(const AssetSource& assets, const std::string& entry) {
    auto bytes = assets.get(entry);
    const std::string where = assets.origin(entry) + ": " + entry;
    if (bytes.size() > glsl::kMaxSpirvWords * 4)
        throw Error(where + ": " + std::to_string(bytes.size()) +
                    " bytes of SPIR-V, beyond the limit of " +
                    std::to_string(glsl::kMaxSpirvWords * 4) + " bytes");
    if (bytes.size() < 20 || bytes.size() % 4 != 0)
        throw Error(where + " is not SPIR-V (size " + std::to_string(bytes.size()) +
                    ", expected a multiple of 4, at least 20)");
    std::vector<uint32_t> words(bytes.size() / 4);
    std::memcpy(words.data(), bytes.data(), bytes.size());
    if (words[0] != 0x07230203u) throw Error(where + " is not SPIR-V (bad magic number)");
    if (const std::string problem = glsl::spirvProblem(words); !problem.empty())
        throw Error(where + ": " + problem);
    return words;
}

// A .reflect that disagrees with its SPIR-V would bind and fill the wrong resources: refused
// before any pipeline is built.
void checkAgainstSpirv(const AssetSource& assets, std::string_view name,
                       const ProgramBinary& binary) {
    const std::string base = "programs/" + std::string(name);
    std::vector<std::string> mismatches;
    try {
        mismatches = glsl::reflectionMismatches(binary.reflection, binary.vertex, binary.fragment);
    } catch (const std::runtime_error& e) {  // not expected: both modules were validated
        throw Error(assets.origin(base + ".frag.spv") + ": " + base + ": " + e.what());
    }
    if (mismatches.empty()) return;
    std::string message = assets.origin(base + ".reflect") + ": " + base +
                          ".reflect disagrees with " + base + ".vert.spv and .frag.spv:";
    for (const std::string& m : mismatches) message += "\n  " + m;
    throw Error(message);
}

}  // namespace

ProgramBinary loadProgram(const AssetSource& assets, std::string_view name) {
    const std::string base = "programs/" + std::string(name);
    ProgramBinary binary;
    binary.name = std::string(name);
    binary.vertex = spirvWords(assets, base + ".vert.spv");
    binary.fragment = spirvWords(assets, base + ".frag.spv");
    const std::string reflectEntry = base + ".reflect";
    try {
        binary.reflection = glsl::parseReflection(asText(assets.get(reflectEntry)),
                                                  assets.origin(reflectEntry) + ":" + reflectEntry);
    } catch (const std::runtime_error& e) {
        throw Error(e.what());
    }
    checkAgainstSpirv(assets, name, binary);
    binary.origin = assets.origin(base + ".frag.spv") + ": " + base;
    return binary;
}

GpuProgram::GpuProgram(const vk::Device& device, ProgramBinary binary) {
    checkProgramLimits(binary, device.properties().limits);
    name_ = std::move(binary.name);
    reflection_ = std::move(binary.reflection);
    vertex_ = vk::createShaderModule(device, binary.vertex);
    fragment_ = vk::createShaderModule(device, binary.fragment);

    const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    if (reflection_.uniformBlockSize > 0)
        bindings.push_back({reflection_.uniformBlockBinding,
                            VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, stages, nullptr});
    for (const auto& sampler : reflection_.samplers)
        bindings.push_back(
            {sampler.binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, stages, nullptr});
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.bindingCount = static_cast<uint32_t>(bindings.size());
    setInfo.pBindings = bindings.data();
    VkDescriptorSetLayout setLayout;
    VK_CHECK(vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &setLayout));
    setLayout_ = vk::UniqueDescriptorSetLayout(device, setLayout);

    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout;
    VkPipelineLayout layout;
    VK_CHECK(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout));
    layout_ = vk::UniquePipelineLayout(device, layout);
}

}  // namespace crystals
