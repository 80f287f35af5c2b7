// Move-only owners of Vulkan handles. Every object the engine creates lives in one of these,
// so destruction runs in reverse order of construction, never by hand-kept lists.
#pragma once

#include <cstddef>
#include <type_traits>
#include <utility>

#include "core/non_copyable.hpp"
#include "vk/loader.hpp"

namespace crystals::vk {

// Owns `Handle` and what releasing it needs (`Parent`: the device it came from, say), and
// releases it with `Release(parent, handle)` when it is reset, replaced or destroyed.
template <typename Handle, typename Parent, auto Release>
class Unique : NonCopyable {
  public:
    Unique() = default;
    Unique(Parent parent, Handle handle) : parent_(parent), handle_(handle) {}
    explicit Unique(Handle handle) requires std::is_same_v<Parent, std::nullptr_t>
        : handle_(handle) {}
    Unique(Unique&& other) noexcept
        : parent_(other.parent_), handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
    Unique& operator=(Unique&& other) noexcept {
        if (this != &other) {
            reset();
            parent_ = other.parent_;
            handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
        }
        return *this;
    }
    ~Unique() { reset(); }

    void reset() noexcept {
        if (handle_ != VK_NULL_HANDLE) Release(parent_, handle_);
        handle_ = VK_NULL_HANDLE;
    }
    Handle get() const { return handle_; }
    operator Handle() const { return handle_; }  // NOLINT: handles pass to Vulkan calls as is
    explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }

  private:
    Parent parent_{};
    Handle handle_ = VK_NULL_HANDLE;
};

// `Destroy` names volk's global entry point itself: the pointer is read at destruction time,
// once it is loaded.
template <typename Handle, auto& Destroy>
void destroyTopLevel(std::nullptr_t, Handle handle) noexcept {
    Destroy(handle, nullptr);
}
template <typename Parent, typename Handle, auto& Destroy>
void destroyChild(Parent parent, Handle handle) noexcept {
    Destroy(parent, handle, nullptr);
}

// Destroyed by `Destroy(handle, nullptr)`: VkInstance, VkDevice.
template <typename Handle, auto& Destroy>
using TopLevelHandle = Unique<Handle, std::nullptr_t, destroyTopLevel<Handle, Destroy>>;
// Created from a VkInstance, destroyed by `Destroy(instance, handle, nullptr)`.
template <typename Handle, auto& Destroy>
using InstanceHandle = Unique<Handle, VkInstance, destroyChild<VkInstance, Handle, Destroy>>;
// Created from a VkDevice, destroyed by `Destroy(device, handle, nullptr)`.
template <typename Handle, auto& Destroy>
using DeviceHandle = Unique<Handle, VkDevice, destroyChild<VkDevice, Handle, Destroy>>;

using UniqueInstance = TopLevelHandle<VkInstance, vkDestroyInstance>;
using UniqueDebugMessenger =
    InstanceHandle<VkDebugUtilsMessengerEXT, vkDestroyDebugUtilsMessengerEXT>;
using UniqueSurface = InstanceHandle<VkSurfaceKHR, vkDestroySurfaceKHR>;
using UniqueDevice = TopLevelHandle<VkDevice, vkDestroyDevice>;

using UniqueBuffer = DeviceHandle<VkBuffer, vkDestroyBuffer>;
using UniqueMemory = DeviceHandle<VkDeviceMemory, vkFreeMemory>;
using UniqueImage = DeviceHandle<VkImage, vkDestroyImage>;
using UniqueImageView = DeviceHandle<VkImageView, vkDestroyImageView>;
using UniqueSampler = DeviceHandle<VkSampler, vkDestroySampler>;
using UniqueShaderModule = DeviceHandle<VkShaderModule, vkDestroyShaderModule>;
using UniquePipelineLayout = DeviceHandle<VkPipelineLayout, vkDestroyPipelineLayout>;
using UniquePipeline = DeviceHandle<VkPipeline, vkDestroyPipeline>;
using UniqueDescriptorSetLayout = DeviceHandle<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using UniqueDescriptorPool = DeviceHandle<VkDescriptorPool, vkDestroyDescriptorPool>;
using UniqueFramebuffer = DeviceHandle<VkFramebuffer, vkDestroyFramebuffer>;
using UniqueRenderPass = DeviceHandle<VkRenderPass, vkDestroyRenderPass>;
using UniqueCommandPool = DeviceHandle<VkCommandPool, vkDestroyCommandPool>;
using UniqueFence = DeviceHandle<VkFence, vkDestroyFence>;
using UniqueSemaphore = DeviceHandle<VkSemaphore, vkDestroySemaphore>;
using UniqueSwapchain = DeviceHandle<VkSwapchainKHR, vkDestroySwapchainKHR>;

}  // namespace crystals::vk
