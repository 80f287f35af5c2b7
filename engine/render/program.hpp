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
};

// Reads programs/NAME.vert.spv, programs/NAME.frag.spv and programs/NAME.reflect.
ProgramBinary loadProgram(const AssetSource& assets, std::string_view name);

class GpuProgram {
  public:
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
