// Render passes, pipelines, queue families and swapchains on the emulated device: sample counts
// within its limits, the portability subset's pipeline rules, the emulated queue families
// translated to lavapipe's one, and a swapchain within the surface's emulated capabilities.
#include <algorithm>

#include "format_rules.hpp"
#include "layer_calls.hpp"

namespace device_profile {
namespace {

bool checkAttachmentSamples(const DeviceState& d, VkFormat format, VkSampleCountFlagBits samples,
                            const char* call) {
    const VkPhysicalDeviceLimits l = emulatedLimits(d.physical);
    const VkFormatProperties f = emulatedFormat(d.physical, format);
    const VkImageUsageFlags usage =
        f.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT
            ? VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT
            : VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    if (allowedSamples(l, format, usage) & samples) return true;
    reject(call, "an attachment of " + std::to_string(int(samples)) +
                     " samples is above framebufferColorSampleCounts/DepthSampleCounts");
    return false;
}

bool checkPipeline(const DeviceState& d, const VkGraphicsPipelineCreateInfo& p) {
    const Portability& port = profile().portability;
    if (p.pRasterizationState && p.pRasterizationState->lineWidth != 1.0f &&
        !d.enabledFeatures.wideLines) {
        reject("vkCreateGraphicsPipelines", "lineWidth is not 1 without the wideLines feature");
        return false;
    }
    if (!port.offered) return true;
    if (p.pInputAssemblyState &&
        p.pInputAssemblyState->topology == VK_PRIMITIVE_TOPOLOGY_TRIANGLE_FAN &&
        !port.features.triangleFans) {
        reject("vkCreateGraphicsPipelines", "triangle fans, and the portability subset has none");
        return false;
    }
    if (p.pVertexInputState)
        for (uint32_t i = 0; i < p.pVertexInputState->vertexBindingDescriptionCount; ++i) {
            const uint32_t stride = p.pVertexInputState->pVertexBindingDescriptions[i].stride;
            if (stride % port.vertexStrideAlignment) {
                reject("vkCreateGraphicsPipelines",
                       "vertex binding stride " + std::to_string(stride) +
                           " is not a multiple of minVertexInputBindingStrideAlignment " +
                           std::to_string(port.vertexStrideAlignment));
                return false;
            }
        }
    return true;
}

// Every attachment of a render pass (VkRenderPassCreateInfo or VkRenderPassCreateInfo2) with
// a sample count the emulated device has for its format.
template <class Info>
bool attachmentsAllowed(DeviceState& d, const Info& info, const char* call) {
    if (!d.emulated) return true;
    for (uint32_t i = 0; i < info.attachmentCount; ++i)
        if (!checkAttachmentSamples(d, info.pAttachments[i].format, info.pAttachments[i].samples,
                                    call))
            return false;
    return true;
}

}  // namespace

VkResult CreateRenderPass(VkDevice device, const VkRenderPassCreateInfo* info,
                          const VkAllocationCallbacks* allocator, VkRenderPass* pass) {
    DeviceState& d = deviceState(key(device));
    if (!attachmentsAllowed(d, *info, "vkCreateRenderPass")) return VK_ERROR_FORMAT_NOT_SUPPORTED;
    return d.next.CreateRenderPass(device, info, allocator, pass);
}

VkResult CreateRenderPass2(VkDevice device, const VkRenderPassCreateInfo2* info,
                           const VkAllocationCallbacks* allocator, VkRenderPass* pass) {
    DeviceState& d = deviceState(key(device));
    if (!attachmentsAllowed(d, *info, "vkCreateRenderPass2")) return VK_ERROR_FORMAT_NOT_SUPPORTED;
    return d.next.CreateRenderPass2(device, info, allocator, pass);
}

VkResult CreateGraphicsPipelines(VkDevice device, VkPipelineCache cache, uint32_t count,
                                 const VkGraphicsPipelineCreateInfo* infos,
                                 const VkAllocationCallbacks* allocator, VkPipeline* pipelines) {
    DeviceState& d = deviceState(key(device));
    if (d.emulated)
        for (uint32_t i = 0; i < count; ++i)
            if (!checkPipeline(d, infos[i])) {
                std::fill(pipelines, pipelines + count, VkPipeline(VK_NULL_HANDLE));
                return VK_ERROR_FEATURE_NOT_PRESENT;
            }
    return d.next.CreateGraphicsPipelines(device, cache, count, infos, allocator, pipelines);
}

VkResult CreateEvent(VkDevice device, const VkEventCreateInfo* info,
                     const VkAllocationCallbacks* allocator, VkEvent* event) {
    DeviceState& d = deviceState(key(device));
    if (d.emulated && profile().portability.offered && !profile().portability.features.events) {
        reject("vkCreateEvent", "the portability subset has no events");
        return VK_ERROR_FEATURE_NOT_PRESENT;
    }
    return d.next.CreateEvent(device, info, allocator, event);
}

VkResult CreateCommandPool(VkDevice device, const VkCommandPoolCreateInfo* info,
                           const VkAllocationCallbacks* allocator, VkCommandPool* pool) {
    DeviceState& d = deviceState(key(device));
    if (!d.emulated) return d.next.CreateCommandPool(device, info, allocator, pool);
    if (info->queueFamilyIndex >= profile().queueFamilies.size()) {
        reject("vkCreateCommandPool",
               "queueFamilyIndex " + std::to_string(info->queueFamilyIndex) + " does not exist");
        return VK_ERROR_INITIALIZATION_FAILED;
    }
    VkCommandPoolCreateInfo real = *info;
    real.queueFamilyIndex = 0;
    return d.next.CreateCommandPool(device, &real, allocator, pool);
}

void CmdPipelineBarrier(VkCommandBuffer cmd, VkPipelineStageFlags src, VkPipelineStageFlags dst,
                        VkDependencyFlags flags, uint32_t memoryCount,
                        const VkMemoryBarrier* memoryBarriers, uint32_t bufferCount,
                        const VkBufferMemoryBarrier* bufferBarriers, uint32_t imageCount,
                        const VkImageMemoryBarrier* imageBarriers) {
    DeviceState& d = deviceState(key(cmd));
    if (!d.emulated)
        return d.next.CmdPipelineBarrier(cmd, src, dst, flags, memoryCount, memoryBarriers,
                                         bufferCount, bufferBarriers, imageCount, imageBarriers);
    // A transfer between emulated families is none on lavapipe's one family.
    std::vector<VkBufferMemoryBarrier> buffers(bufferBarriers, bufferBarriers + bufferCount);
    std::vector<VkImageMemoryBarrier> images(imageBarriers, imageBarriers + imageCount);
    for (auto& b : buffers) b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    for (auto& b : images) b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    d.next.CmdPipelineBarrier(cmd, src, dst, flags, memoryCount, memoryBarriers, bufferCount,
                              buffers.data(), imageCount, images.data());
}

VkResult CreateBuffer(VkDevice device, const VkBufferCreateInfo* info,
                      const VkAllocationCallbacks* allocator, VkBuffer* buffer) {
    DeviceState& d = deviceState(key(device));
    VkBufferCreateInfo real = *info;
    if (d.emulated) real.sharingMode = VK_SHARING_MODE_EXCLUSIVE;  // lavapipe has one family
    return d.next.CreateBuffer(device, &real, allocator, buffer);
}

VkResult CreateSwapchainKHR(VkDevice device, const VkSwapchainCreateInfoKHR* info,
                            const VkAllocationCallbacks* allocator, VkSwapchainKHR* swapchain) {
    DeviceState& d = deviceState(key(device));
    if (!d.emulated) return d.next.CreateSwapchainKHR(device, info, allocator, swapchain);
    const SurfaceProfile& s = profile().surface;
    if (s.minImageCount && (info->minImageCount < s.minImageCount ||
                            (s.maxImageCount && info->minImageCount > s.maxImageCount))) {
        reject("vkCreateSwapchainKHR", "minImageCount " + std::to_string(info->minImageCount) +
                                           " is outside the surface's " +
                                           std::to_string(s.minImageCount) + ".." +
                                           std::to_string(s.maxImageCount));
        return VK_ERROR_INITIALIZATION_FAILED;
    }
    if (!s.presentModes.empty() && std::find(s.presentModes.begin(), s.presentModes.end(),
                                             info->presentMode) == s.presentModes.end()) {
        reject("vkCreateSwapchainKHR",
               "present mode " + std::to_string(int(info->presentMode)) + " is not offered");
        return VK_ERROR_INITIALIZATION_FAILED;
    }
    if (!s.formats.empty() &&
        std::none_of(s.formats.begin(), s.formats.end(), [&](const VkSurfaceFormatKHR& f) {
            return f.format == info->imageFormat && f.colorSpace == info->imageColorSpace;
        })) {
        reject("vkCreateSwapchainKHR",
               "image format " + std::to_string(int(info->imageFormat)) + " is not offered");
        return VK_ERROR_INITIALIZATION_FAILED;
    }
    VkSwapchainCreateInfoKHR real = *info;
    real.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;  // lavapipe has one family
    real.queueFamilyIndexCount = 0;
    real.pQueueFamilyIndices = nullptr;
    return d.next.CreateSwapchainKHR(device, &real, allocator, swapchain);
}

}  // namespace device_profile
