// Lavapipe under the Khronos validation layer, for the tests that run the engine's Vulkan code
// in their own process: the instance, the device, and a fixture that fails its test on any
// validation message (the log holds the messages). Header-only; the test's target adds
// tests/ to its include path and links crystals_vk (or a library above it).
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "support/captured_log.hpp"
#include "vk/device.hpp"
#include "vk/instance.hpp"
#include "vk/physical_device.hpp"

namespace crystals::test {

struct ValidatedLavapipe {
    explicit ValidatedLavapipe(const Log& log)
        : instance({.validation = true}, log, report),
          gpus(vk::listGpus(instance)),
          device(vk::chooseGpu(gpus, "llvmpipe"), VK_NULL_HANDLE, log) {}

    vk::ValidationReport report;  // outlives the instance: its destruction is validated too
    vk::Instance instance;
    std::vector<vk::GpuInfo> gpus;
    vk::Device device;
};

class LavapipeTest : public testing::Test {
  protected:
    ~LavapipeTest() override { EXPECT_EQ(engine_.report.messages, 0u) << log_.text(); }

    CapturedLog log_;
    ValidatedLavapipe engine_{log_.log()};
    const vk::Device& device_ = engine_.device;
};

}  // namespace crystals::test
