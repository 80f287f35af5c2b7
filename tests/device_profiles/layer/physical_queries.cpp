// What the application is told about the physical device: properties and limits, features,
// device extensions, memory types and heaps, queue families.
#include <algorithm>
#include <cstring>

#include "enumeration.hpp"
#include "layer_calls.hpp"

namespace device_profile {
namespace {

// The profile's queue families handed out (the count alone without `out`), each through `set`.
template <typename T, typename Set>
void copyFamilies(uint32_t* count, T* out, Set&& set) {
    const auto& families = profile().queueFamilies;
    if (!out) {
        *count = static_cast<uint32_t>(families.size());
        return;
    }
    *count = std::min<uint32_t>(*count, families.size());
    for (uint32_t i = 0; i < *count; ++i) set(out[i], families[i].properties);
}

void overrideProperties(VkPhysicalDevice physical, VkPhysicalDeviceProperties& p) {
    const Profile& pr = profile();
    std::snprintf(p.deviceName, sizeof p.deviceName, "%s", pr.name.c_str());
    if (pr.vendorID) p.vendorID = *pr.vendorID;
    if (pr.deviceID) p.deviceID = *pr.deviceID;
    // Never above the driver's: what the application may use must exist below.
    if (pr.apiVersion) p.apiVersion = std::min(p.apiVersion, *pr.apiVersion);
    if (pr.driverVersion) p.driverVersion = *pr.driverVersion;
    if (pr.type) p.deviceType = *pr.type;
    if (pr.pipelineCacheUUID)
        std::memcpy(p.pipelineCacheUUID, pr.pipelineCacheUUID->data(), VK_UUID_SIZE);
    p.limits = emulatedLimits(physical);
}

void overrideChain(void* pNext) {
    const Profile& pr = profile();
    for (auto* s = static_cast<VkBaseOutStructure*>(pNext); s; s = s->pNext) {
        if (s->sType == VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES) {
            auto* d = reinterpret_cast<VkPhysicalDeviceDriverProperties*>(s);
            if (pr.driverID) d->driverID = *pr.driverID;
            if (!pr.driverName.empty())
                std::snprintf(d->driverName, sizeof d->driverName, "%s", pr.driverName.c_str());
            if (!pr.driverInfo.empty())
                std::snprintf(d->driverInfo, sizeof d->driverInfo, "%s", pr.driverInfo.c_str());
        } else if (s->sType ==
                   VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PORTABILITY_SUBSET_PROPERTIES_KHR) {
            reinterpret_cast<VkPhysicalDevicePortabilitySubsetPropertiesKHR*>(s)
                ->minVertexInputBindingStrideAlignment = pr.portability.vertexStrideAlignment;
        } else if (s->sType == VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PORTABILITY_SUBSET_FEATURES_KHR) {
            auto* f = reinterpret_cast<VkPhysicalDevicePortabilitySubsetFeaturesKHR*>(s);
            void* next = f->pNext;
            *f = pr.portability.features;
            f->sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PORTABILITY_SUBSET_FEATURES_KHR;
            f->pNext = next;
        }
    }
}

void overrideFeatures(VkPhysicalDeviceFeatures& f) {
    auto* bits = reinterpret_cast<VkBool32*>(&f);
    for (size_t i = 0; i < profile().features.size(); ++i)
        bits[i] = bits[i] && profile().features[i];
}

}  // namespace

VkPhysicalDeviceLimits emulatedLimits(VkPhysicalDevice physical) {
    VkPhysicalDeviceProperties real{};
    instanceNext(key(physical)).GetPhysicalDeviceProperties(physical, &real);
    VkPhysicalDeviceLimits limits = real.limits;
    for (const LimitSetting& s : profile().limits) applyLimit(limits, s);
    // Sample counts the driver cannot render are not offered.
    limits.framebufferColorSampleCounts &= real.limits.framebufferColorSampleCounts;
    limits.framebufferDepthSampleCounts &= real.limits.framebufferDepthSampleCounts;
    limits.framebufferStencilSampleCounts &= real.limits.framebufferStencilSampleCounts;
    limits.sampledImageColorSampleCounts &= real.limits.sampledImageColorSampleCounts;
    limits.sampledImageDepthSampleCounts &= real.limits.sampledImageDepthSampleCounts;
    return limits;
}

void GetPhysicalDeviceProperties(VkPhysicalDevice physical, VkPhysicalDeviceProperties* p) {
    instanceNext(key(physical)).GetPhysicalDeviceProperties(physical, p);
    if (emulates(physical)) overrideProperties(physical, *p);
}

void GetPhysicalDeviceProperties2(VkPhysicalDevice physical, VkPhysicalDeviceProperties2* p) {
    instanceNext(key(physical)).GetPhysicalDeviceProperties2(physical, p);
    if (!emulates(physical)) return;
    overrideProperties(physical, p->properties);
    overrideChain(p->pNext);
}

void GetPhysicalDeviceFeatures(VkPhysicalDevice physical, VkPhysicalDeviceFeatures* f) {
    instanceNext(key(physical)).GetPhysicalDeviceFeatures(physical, f);
    if (emulates(physical)) overrideFeatures(*f);
}

void GetPhysicalDeviceFeatures2(VkPhysicalDevice physical, VkPhysicalDeviceFeatures2* f) {
    instanceNext(key(physical)).GetPhysicalDeviceFeatures2(physical, f);
    if (!emulates(physical)) return;
    overrideFeatures(f->features);
    overrideChain(f->pNext);
}

VkResult EnumerateDeviceExtensionProperties(VkPhysicalDevice physical, const char* layer,
                                            uint32_t* count, VkExtensionProperties* out) {
    const InstanceNext& n = instanceNext(key(physical));
    if (layer || !emulates(physical))
        return n.EnumerateDeviceExtensionProperties(physical, layer, count, out);
    uint32_t realCount = 0;
    n.EnumerateDeviceExtensionProperties(physical, nullptr, &realCount, nullptr);
    std::vector<VkExtensionProperties> real(realCount);
    n.EnumerateDeviceExtensionProperties(physical, nullptr, &realCount, real.data());
    std::vector<VkExtensionProperties> offered;
    for (const auto& extension : profile().extensions) {
        // Named, not a structured binding: clang 14 (Debian 12) captures none in a lambda.
        const std::string& name = extension.first;
        const auto version = extension.second;
        const bool below = std::any_of(real.begin(), real.end(),
                                       [&](const auto& e) { return name == e.extensionName; });
        // The portability subset is the layer's own: lavapipe has no such restrictions.
        if (!below && name != "VK_KHR_portability_subset") continue;
        VkExtensionProperties e{};
        std::snprintf(e.extensionName, sizeof e.extensionName, "%s", name.c_str());
        e.specVersion = version;
        offered.push_back(e);
    }
    return copyOut(offered, count, out);
}

void GetPhysicalDeviceMemoryProperties(VkPhysicalDevice physical,
                                       VkPhysicalDeviceMemoryProperties* m) {
    instanceNext(key(physical)).GetPhysicalDeviceMemoryProperties(physical, m);
    if (emulates(physical)) *m = profile().memory;
}

void GetPhysicalDeviceMemoryProperties2(VkPhysicalDevice physical,
                                        VkPhysicalDeviceMemoryProperties2* m) {
    instanceNext(key(physical)).GetPhysicalDeviceMemoryProperties2(physical, m);
    if (emulates(physical)) m->memoryProperties = profile().memory;
}

void GetPhysicalDeviceQueueFamilyProperties(VkPhysicalDevice physical, uint32_t* count,
                                            VkQueueFamilyProperties* out) {
    if (!emulates(physical))
        return instanceNext(key(physical))
            .GetPhysicalDeviceQueueFamilyProperties(physical, count, out);
    copyFamilies(count, out,
                 [](VkQueueFamilyProperties& to, const VkQueueFamilyProperties& p) { to = p; });
}

void GetPhysicalDeviceQueueFamilyProperties2(VkPhysicalDevice physical, uint32_t* count,
                                             VkQueueFamilyProperties2* out) {
    if (!emulates(physical))
        return instanceNext(key(physical))
            .GetPhysicalDeviceQueueFamilyProperties2(physical, count, out);
    copyFamilies(count, out, [](VkQueueFamilyProperties2& to, const VkQueueFamilyProperties& p) {
        to.queueFamilyProperties = p;
    });
}

}  // namespace device_profile
