// Descriptor sets for the GL-dialect programs, written from their reflection: the uniform
// block's binding gets the uniform ring, each sampler the image named like it.
#pragma once

#include <span>
#include <string_view>

#include "render/programs/gpu_program.hpp"
#include "vk/handle.hpp"

namespace crystals {

class DescriptorPool;
void freeDescriptorSet(DescriptorPool* pool, VkDescriptorSet set) noexcept;
// A set, returned to its pool when its owner goes (a reloaded program's old set): the GPU
// must be done with it by then.
using DescriptorSet = vk::Unique<VkDescriptorSet, DescriptorPool*, freeDescriptorSet>;

class DescriptorPool {
  public:
    DescriptorPool(const vk::Device& device, uint32_t maxSets);
    DescriptorPool(const DescriptorPool&) = delete;  // its sets point at it
    DescriptorPool& operator=(const DescriptorPool&) = delete;
    DescriptorSet allocate(VkDescriptorSetLayout layout);

  private:
    friend void freeDescriptorSet(DescriptorPool* pool, VkDescriptorSet set) noexcept;
    const vk::Device* device_;
    vk::UniqueDescriptorPool pool_;
};

struct SamplerBinding {
    std::string_view name;  // the sampler uniform's name in GLSL
    VkImageView view;
    VkSampler sampler;
    VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;  // while the shaders sample it
};

// Throws crystals::Error naming the program and the sampler when the program declares a
// sampler that `samplers` does not provide.
void writeProgramSet(const vk::Device& device, VkDescriptorSet set, const GpuProgram& program,
                     VkBuffer uniformRing, std::span<const SamplerBinding> samplers);

}  // namespace crystals
