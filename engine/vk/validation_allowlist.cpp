#include "vk/validation_allowlist.hpp"

#include <algorithm>
#include <iterator>

namespace crystals::vk {
namespace {

// The same deliberate use, as each layer names it: 1.3.239 (Debian 12) and 1.4.309 (Debian 13).
constexpr AllowedMessage kAllowed[] = {
    {"UNASSIGNED-BestPractices-vkCreateInstance-specialuse-extension-debugging",
     "VK_EXT_debug_utils and VK_EXT_validation_features are what --validate itself needs; "
     "they are enabled with --validate only"},
    {"BestPractices-specialuse-extension",
     "VK_EXT_debug_utils is what --validate itself needs (the layers' messages come through "
     "it); it is enabled with --validate only"},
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
