#include "render/descriptors.hpp"

#include <vector>

#include "core/error.hpp"
#include "vk/check.hpp"

namespace crystals {

DescriptorPool::DescriptorPool(const vk::Device& device, uint32_t maxSets) : device_(&device) {
    VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, maxSets},
                                    {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, maxSets * 4}};
    VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    info.maxSets = maxSets;
    info.poolSizeCount = 2;
    info.pPoolSizes = sizes;
    VkDescriptorPool pool;
    VK_CHECK(vkCreateDescriptorPool(device, &info, nullptr, &pool));
    pool_ = vk::UniqueDescriptorPool(device, pool);
}

DescriptorSet DescriptorPool::allocate(VkDescriptorSetLayout layout) {
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorPool = pool_;
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout;
    VkDescriptorSet set;
    VK_CHECK(vkAllocateDescriptorSets(*device_, &info, &set));
    return DescriptorSet(this, set);
}

void freeDescriptorSet(DescriptorPool* pool, VkDescriptorSet set) noexcept {
    // Runs in destructors, where throwing is wrong: a failure is logged.
    VK_CHECK_LOG(pool->device_->log(), vkFreeDescriptorSets(*pool->device_, pool->pool_, 1, &set));
}

void writeProgramSet(const vk::Device& device, VkDescriptorSet set, const GpuProgram& program,
                     VkBuffer uniformRing, std::span<const SamplerBinding> samplers) {
    const glsl::Reflection& r = program.reflection();
    std::vector<VkWriteDescriptorSet> writes;
    std::vector<VkDescriptorImageInfo> images;
    images.reserve(r.samplers.size());
    VkDescriptorBufferInfo bufferInfo{uniformRing, 0, r.uniformBlockSize};
    if (r.uniformBlockSize > 0) {
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstSet = set;
        w.dstBinding = r.uniformBlockBinding;
        w.descriptorCount = 1;
        w.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
        w.pBufferInfo = &bufferInfo;
        writes.push_back(w);
    }
    for (const auto& s : r.samplers) {
        const SamplerBinding* match = nullptr;
        for (const auto& b : samplers)
            if (b.name == s.name) match = &b;
        if (!match) {
            std::string known;
            for (const auto& b : samplers)
                known += (known.empty() ? "" : ", ") + std::string(b.name);
            throw Error("program " + program.name() + ": sampler " + s.name +
                        " is not provided by the engine (it provides: " + known + ")");
        }
        images.push_back({match->sampler, match->view, match->layout});
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstSet = set;
        w.dstBinding = s.binding;
        w.descriptorCount = 1;
        w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        w.pImageInfo = &images.back();
        writes.push_back(w);
    }
    vkUpdateDescriptorSets(device, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
}

}  // namespace crystals
