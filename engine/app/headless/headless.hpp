// The headless program: frames rendered off screen on any Vulkan device (lavapipe in CI),
// written as PNG, or timed with --benchmark.
#pragma once

#include "cli/options.hpp"

namespace crystals {

class Log;
namespace vk {
struct ValidationReport;
}

int runHeadless(const Options& options, const Log& log, vk::ValidationReport& report);
// --list-gpus
int listDevices(const Options& options, const Log& log, vk::ValidationReport& report);

}  // namespace crystals
