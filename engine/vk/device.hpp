// The logical device and its queues: graphics, and presentation when a surface is given (the
// same queue unless the graphics family cannot present).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/non_copyable.hpp"
#include "vk/allocator.hpp"
#include "vk/handle.hpp"
#include "vk/physical_device.hpp"
#include "vk/pipeline_cache.hpp"

namespace crystals {
class Log;
}

namespace crystals::vk {

class Device : NonMovable {
  public:
    // `surface` may be VK_NULL_HANDLE (headless): then no swapchain extension is enabled.
    // `log` outlives the device: failures in destructors, which must not throw, go there.
    // `pipelineCache`: the initial data of the pipeline cache every pipeline is created with
    // (empty: an empty cache); nullopt: no cache.
    Device(const GpuInfo& gpu, VkSurfaceKHR surface, const Log& log,
           std::optional<std::span<const std::byte>> pipelineCache = std::nullopt);

    VkDevice get() const { return device_; }
    operator VkDevice() const { return device_; }  // NOLINT
    VkPhysicalDevice physical() const { return physical_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    const VkPhysicalDeviceMemoryProperties& memory() const { return memory_; }
    VkQueue queue() const { return queue_; }
    const Log& log() const { return *log_; }
    uint32_t queueFamily() const { return queueFamily_; }
    // The queue that presents: the graphics queue, unless its family cannot present.
    VkQueue presentQueue() const { return presentQueue_; }
    uint32_t presentFamily() const { return presentFamily_; }

    // Where buffers' and images' memory comes from (vk/memory.hpp). It changes as resources
    // come and go, the device itself does not: a const device hands it out.
    Allocator& allocator() const { return *allocator_; }
    // A memory type allowed by `typeBits` with all of `required`; throws when there is none.
    uint32_t memoryType(uint32_t typeBits, VkMemoryPropertyFlags required) const;
    // Sample counts usable for both colour and depth framebuffer attachments.
    VkSampleCountFlags framebufferSampleCounts() const;
    // VK_KHR_depth_stencil_resolve (with VK_KHR_create_renderpass2) is enabled: a render pass
    // can resolve a multisampled depth (used when an effect samples depthTexture under MSAA).
    bool depthResolve() const { return depthResolve_; }
    // VK_NULL_HANDLE without a cache.
    VkPipelineCache pipelineCache() const { return cache_ ? cache_->get() : VK_NULL_HANDLE; }
    // What the cache holds now; nullopt without a cache.
    std::optional<std::vector<std::byte>> pipelineCacheData() const;

  private:
    void chooseQueueFamilies(VkSurfaceKHR surface);

    const Log* log_;
    VkPhysicalDevice physical_;
    VkPhysicalDeviceProperties properties_;
    VkPhysicalDeviceMemoryProperties memory_;
    uint32_t queueFamily_ = 0;
    uint32_t presentFamily_ = 0;
    UniqueDevice device_;
    VkQueue queue_ = VK_NULL_HANDLE;
    VkQueue presentQueue_ = VK_NULL_HANDLE;
    bool depthResolve_ = false;
    std::optional<PipelineCache> cache_;    // after device_: destroyed before it
    std::unique_ptr<Allocator> allocator_;  // after device_: its blocks freed before it
};

}  // namespace crystals::vk
