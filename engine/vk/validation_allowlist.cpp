#include "vk/validation_allowlist.hpp"

#include <algorithm>
#include <iterator>

namespace crystals::vk {
namespace {

constexpr AllowedMessage kAllowed[] = {
    {"UNASSIGNED-BestPractices-vkCreateInstance-specialuse-extension-debugging",
     "VK_EXT_debug_utils and VK_EXT_validation_features are what --validate itself needs; "
     "they are enabled with --validate only"},
    {"UNASSIGNED-BestPractices-vkAllocateMemory-small-allocation",
     "one allocation per long-lived image or buffer, a few dozen made at start and on resize, "
     "far below maxMemoryAllocationCount; a sub-allocator would gain nothing measurable"},
    {"UNASSIGNED-BestPractices-vkBindMemory-small-dedicated-allocation",
     "the same one-allocation-per-resource design as small-allocation"},
    {"UNASSIGNED-BestPractices-vkCreateCommandPool-command-buffer-reset",
     "each frame in flight re-records its own command buffer from one pool; a pool per frame "
     "in flight would only move the reset"},
};

}  // namespace

std::span<const AllowedMessage> allowedValidationMessages() {
    return kAllowed;
}

const AllowedMessage* findAllowedMessage(std::string_view id) {
    const auto* found = std::find_if(std::begin(kAllowed), std::end(kAllowed),
                                     [&](const AllowedMessage& m) { return m.id == id; });
    return found == std::end(kAllowed) ? nullptr : found;
}

}  // namespace crystals::vk
