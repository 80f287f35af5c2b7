// The Vulkan layer states facts; here the ones an option caused are worded as that option:
// --validate and --gpu. (--vsync off is worded where the window makes its swapchain.)
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/options.hpp"
#include "core/error.hpp"
#include "vk/instance.hpp"
#include "vk/physical_device.hpp"

namespace crystals {

// The instance for `o` (--validate), with `extensions` (a window's surface needs some).
inline vk::Instance createInstanceFor(const Options& o, std::vector<std::string> extensions,
                                      const Log& log, vk::ValidationReport& report) {
    try {
        return vk::Instance({o.validate, std::move(extensions)}, log, report);
    } catch (const vk::ValidationUnavailable& e) {
        throw Error(std::string("--validate: ") + e.what());
    }
}

// The device --gpu names, or the best one without it.
inline const vk::GpuInfo& chooseGpuFor(const Options& o, const std::vector<vk::GpuInfo>& gpus) {
    try {
        return vk::chooseGpu(gpus, o.gpu);
    } catch (const vk::GpuRequestError& e) {
        const std::string option = "--gpu " + *o.gpu + ": ";
        using Reason = vk::GpuRequestError::Reason;
        if (e.reason == Reason::NoSuchIndex)
            throw Error(option + "no device has that index (there are " +
                        std::to_string(gpus.size()) + "; see --list-gpus)");
        if (e.reason == Reason::NoSuchName)
            throw Error(option + "no device name contains it; devices:\n" + vk::describeGpus(gpus));
        throw Error(option + e.what());  // Reason::Unusable: the device's name and what it lacks
    }
}

}  // namespace crystals
