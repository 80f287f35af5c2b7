// The Vulkan instance, with Khronos validation and a debug messenger when asked. Every
// validation message at warning level or above is logged and counted: tests and --validate
// runs fail when the count is not zero at the end.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/non_copyable.hpp"
#include "vk/handle.hpp"

namespace crystals {
class Log;
}

namespace crystals::vk {

struct InstanceConfig {
    bool validation = false;
    std::vector<std::string> extensions;  // e.g. what GLFW needs for a surface
};

// Validation was asked for and cannot be had: what() says what is missing.
class ValidationUnavailable : public Error {
  public:
    using Error::Error;
};

// Outlives the Instance, so that messages sent while it is destroyed (leaked objects) count.
struct ValidationReport {
    uint32_t messages = 0;  // warnings and errors
};

class Instance : NonMovable {
  public:
    // Throws ValidationUnavailable when `config.validation` cannot be honoured.
    Instance(const InstanceConfig& config, const Log& log, ValidationReport& report);

    VkInstance get() const { return instance_; }
    operator VkInstance() const { return instance_; }  // NOLINT
    bool validation() const { return static_cast<bool>(messenger_); }

    struct Counter {
        const Log* log;
        ValidationReport* report;
    };

  private:
    // Destroyed in reverse: the messenger, then the instance (whose destruction may still
    // send messages, through the messenger chained at creation), then the counter.
    std::unique_ptr<Counter> counter_;  // stable address for the messengers' user data
    UniqueInstance instance_;
    UniqueDebugMessenger messenger_;
};

}  // namespace crystals::vk
