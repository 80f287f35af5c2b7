// Lower layers state facts; here the ones an option caused are worded as that option:
// --validate, --gpu, --size, --assets, --effects, --present x11. (--vsync off and --msaa are
// worded where the swapchain and the sample count are chosen.)
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cli/options.hpp"
#include "cli/usage_error.hpp"
#include "core/error.hpp"
#include "vk/instance.hpp"
#include "vk/physical_device.hpp"

namespace crystals {

// Runs `f`; a `Fact` it throws states the fact behind an option, and is thrown again as a
// `Thrown` of `prefix` (the option as the user wrote it, e.g. "--assets: ") and the fact: an
// Error (exit 1) for what the files or the device refuse, a UsageError (exit 2) for a value
// out of range of what exists (an effect's name, a device's index, its largest size).
template <class Fact = Error, class Thrown = Error, class F>
decltype(auto) wordedAs(std::string_view prefix, F&& f) {
    try {
        return f();
    } catch (const Fact& e) {
        throw Thrown(std::string(prefix) + e.what());
    }
}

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
        // A value out of range of the devices there are: a usage error (exit 2).
        if (e.reason == Reason::NoSuchIndex)
            throw UsageError(option + "no device has that index (there are " +
                             std::to_string(gpus.size()) + "; see --list-gpus)");
        if (e.reason == Reason::NoSuchName)
            throw UsageError(option + "no device name contains it; devices:\n" +
                             vk::describeGpus(gpus));
        throw Error(option + e.what());  // Reason::Unusable: the device's name and what it lacks
    }
}

}  // namespace crystals
