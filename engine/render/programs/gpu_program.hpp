// A GL-dialect program on the GPU: its two shader modules, and the descriptor set layout and
// pipeline layout derived from its reflection (set 0: the uniform block as a dynamic UBO at
// its binding, each sampler at its own), so that no binding is written by hand in C++.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "glsl/program.hpp"
#include "vk/device.hpp"
#include "vk/handle.hpp"

namespace crystals {

class AssetSource;

struct ProgramBinary {
    std::string name;
    std::vector<uint32_t> vertex, fragment;
    glsl::Reflection reflection;
    std::string origin;  // for messages: "ARCHIVE: programs/NAME" or the source file; may be empty
};

// Reads programs/NAME.vert.spv, programs/NAME.frag.spv and programs/NAME.reflect, and checks
// them before the GPU sees them: each module valid SPIR-V within glsl's limits (spirvProblem),
// the reflection in agreement with the modules (reflectionMismatches). Throws crystals::Error
// naming the archive, the entry and what is wrong.
ProgramBinary loadProgram(const AssetSource& assets, std::string_view name);

class GpuProgram {
  public:
    // Throws crystals::Error when the program is beyond the device's limits (checkProgramLimits).
    GpuProgram(const vk::Device& device, ProgramBinary binary);

    const std::string& name() const { return name_; }
    const glsl::Reflection& reflection() const { return reflection_; }
    VkShaderModule vertex() const { return vertex_; }
    VkShaderModule fragment() const { return fragment_; }
    VkDescriptorSetLayout setLayout() const { return setLayout_; }
    VkPipelineLayout layout() const { return layout_; }

  private:
    std::string name_;
    glsl::Reflection reflection_;
    vk::UniqueShaderModule vertex_, fragment_;
    vk::UniqueDescriptorSetLayout setLayout_;
    vk::UniquePipelineLayout layout_;
};

}  // namespace crystals
