// The loader's chain as the tests' Vulkan layers (device_profiles/layer, fault_layer) walk it:
// in vkCreateInstance and vkCreateDevice the loader hands each layer, in the create info's
// pNext, a link info whose pLayerInfo names the next layer's GetProcAddr. A layer takes that
// pointer and moves pLayerInfo on, so that the next layer finds its own, then creates the
// instance or device through the next layer.
#pragma once

#include <vulkan/vk_layer.h>
#include <vulkan/vulkan.h>

namespace layer_chain {

// The loader's link info of `Info` (VkLayerInstanceCreateInfo, VkLayerDeviceCreateInfo) in
// `pNext`; nullptr when there is none.
template <typename Info, VkStructureType type>
Info* linkInfo(const void* pNext) {
    for (auto* p = static_cast<const VkBaseInStructure*>(pNext); p; p = p->pNext) {
        auto* info = reinterpret_cast<Info*>(const_cast<VkBaseInStructure*>(p));
        if (p->sType == type && info->function == VK_LAYER_LINK_INFO) return info;
    }
    return nullptr;
}

// The next layer's vkGetInstanceProcAddr, the chain moved on to the layer after it; nullptr
// when the loader gave no link (the call is then to fail with VK_ERROR_INITIALIZATION_FAILED).
inline PFN_vkGetInstanceProcAddr takeNext(const VkInstanceCreateInfo* info) {
    auto* link = linkInfo<VkLayerInstanceCreateInfo, VK_STRUCTURE_TYPE_LOADER_INSTANCE_CREATE_INFO>(
        info->pNext);
    if (!link) return nullptr;
    const PFN_vkGetInstanceProcAddr next = link->u.pLayerInfo->pfnNextGetInstanceProcAddr;
    link->u.pLayerInfo = link->u.pLayerInfo->pNext;  // the next layer's turn
    return next;
}

// The same for vkCreateDevice: the next layer's vkGetDeviceProcAddr.
inline PFN_vkGetDeviceProcAddr takeNext(const VkDeviceCreateInfo* info) {
    auto* link =
        linkInfo<VkLayerDeviceCreateInfo, VK_STRUCTURE_TYPE_LOADER_DEVICE_CREATE_INFO>(info->pNext);
    if (!link) return nullptr;
    const PFN_vkGetDeviceProcAddr next = link->u.pLayerInfo->pfnNextGetDeviceProcAddr;
    link->u.pLayerInfo = link->u.pLayerInfo->pNext;
    return next;
}

// vkCreateInstance of the next layer, `next` from takeNext.
inline VkResult createInstance(PFN_vkGetInstanceProcAddr next, const VkInstanceCreateInfo* info,
                               const VkAllocationCallbacks* allocator, VkInstance* instance) {
    auto create = reinterpret_cast<PFN_vkCreateInstance>(next(VK_NULL_HANDLE, "vkCreateInstance"));
    return create(info, allocator, instance);
}

}  // namespace layer_chain
