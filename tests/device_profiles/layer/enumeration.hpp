// Vulkan's two-call enumerations as the layer makes them: the driver's list read, and a list of
// its own handed out (the count alone without `out`, VK_INCOMPLETE when `out` is too small).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "profile.hpp"  // Vulkan's headers, with the beta extensions the layer uses

namespace device_profile {

template <typename T>
VkResult copyOut(const std::vector<T>& items, uint32_t* count, T* out) {
    if (!out) {
        *count = static_cast<uint32_t>(items.size());
        return VK_SUCCESS;
    }
    const uint32_t n = std::min<uint32_t>(*count, items.size());
    std::copy_n(items.begin(), n, out);
    *count = n;
    return n < items.size() ? VK_INCOMPLETE : VK_SUCCESS;
}

// What the driver lists through `call` (a Vulkan enumeration: the count, then the items).
template <typename T, typename Call>
VkResult driverList(std::vector<T>& items, Call&& call) {
    uint32_t count = 0;
    const VkResult r = call(&count, nullptr);
    if (r != VK_SUCCESS) return r;
    items.resize(count);
    return call(&count, items.data());
}

// The profile's `wanted` items that the driver lists too (through `call`; `same` compares
// two), handed out.
template <typename T, typename Call, typename Same>
VkResult offeredByBoth(const std::vector<T>& wanted, Call&& call, Same&& same, uint32_t* count,
                       T* out) {
    std::vector<T> real;
    const VkResult r = driverList(real, call);
    if (r != VK_SUCCESS) return r;
    std::vector<T> offered;
    for (const T& w : wanted)
        if (std::any_of(real.begin(), real.end(), [&](const T& g) { return same(g, w); }))
            offered.push_back(w);
    return copyOut(offered, count, out);
}

}  // namespace device_profile
