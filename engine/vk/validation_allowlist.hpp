// The best-practices warnings that --validate lets pass (logged at debug level, not counted),
// each with the reason it is not fixed. docs/validation.md explains them at length; nothing at
// error severity is ever allowed.
#pragma once

#include <span>
#include <string_view>

namespace crystals::vk {

struct AllowedMessage {
    std::string_view id;      // the layer's pMessageIdName
    std::string_view reason;  // one line, printed with the message at debug level
};

std::span<const AllowedMessage> allowedValidationMessages();

// The entry for `id`, or nullptr when a warning with that id must be counted.
const AllowedMessage* findAllowedMessage(std::string_view id);

}  // namespace crystals::vk
