// The device-profile layer's images, devices and queues: usages and sample counts the emulated
// device does not support fail; extensions, features and the portability subset are checked at
// vkCreateDevice; each queue family has its own handle.
#include <cstring>

#include "layer_fixture.hpp"

namespace t = crystals::test;

namespace {

using crystals::test::has;

VkImageCreateInfo image(VkFormat format, VkImageUsageFlags usage, VkSampleCountFlagBits samples) {
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {64, 64, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = samples;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    return info;
}

TEST(Images, AUsageTheFormatDoesNotSupportFails) {
    t::LayerDevice d;
    const VkImageCreateInfo info =
        image(VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, VK_SAMPLE_COUNT_1_BIT);
    VkImage img;
    t::expectRefused([&] { return vkCreateImage(d.device, &info, nullptr, &img); },
                     VK_ERROR_FORMAT_NOT_SUPPORTED,
                     "device profile: vkCreateImage: format 37: COLOR_ATTACHMENT usage needs "
                     "FORMAT_FEATURE_COLOR_ATTACHMENT");
    VkImageFormatProperties p;
    EXPECT_EQ(vkGetPhysicalDeviceImageFormatProperties(
                  d.instance.physical, info.format, info.imageType, info.tiling, info.usage, 0, &p),
              VK_ERROR_FORMAT_NOT_SUPPORTED);
}

TEST(Images, ASampleCountAboveTheLimitFails) {
    t::LayerDevice d;
    VkImageCreateInfo info =
        image(VK_FORMAT_B8G8R8A8_UNORM, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, VK_SAMPLE_COUNT_4_BIT);
    VkImage img;
    ASSERT_EQ(vkCreateImage(d.device, &info, nullptr, &img), VK_SUCCESS);  // 1|4 allowed
    vkDestroyImage(d.device, img, nullptr);
    info.samples = VK_SAMPLE_COUNT_2_BIT;  // lavapipe cannot, the profile says no: 1|4
    t::expectRefused([&] { return vkCreateImage(d.device, &info, nullptr, &img); },
                     VK_ERROR_FORMAT_NOT_SUPPORTED,
                     "device profile: vkCreateImage: 2 samples are above the limits");
}

TEST(Devices, AnExtensionOrFeatureNotOfferedFails) {
    const t::LayerInstance in(false);
    VkDevice device;
    VkResult r = VK_SUCCESS;
    // lavapipe offers VK_KHR_maintenance2 and wideLines; the profile does not. The loader
    // checks extensions against the list the top of the chain enumerates (the layer's) and
    // refuses before the layer's vkCreateDevice runs, which refuses the same way.
    r = t::createDevice(in.physical, {"VK_KHR_portability_subset", "VK_KHR_maintenance2"}, {},
                        &device);
    EXPECT_EQ(r, VK_ERROR_EXTENSION_NOT_PRESENT);
    VkPhysicalDeviceFeatures wide{};
    wide.wideLines = VK_TRUE;
    t::expectRefused(
        [&] { return t::createDevice(in.physical, {"VK_KHR_portability_subset"}, wide, &device); },
        VK_ERROR_FEATURE_NOT_PRESENT,
        "device profile: vkCreateDevice: feature wideLines is enabled but the "
        "device does not offer it");
}

TEST(Devices, ThePortabilitySubsetMustBeEnabled) {
    const t::LayerInstance in(false);
    VkDevice device;
    t::expectRefused([&] { return t::createDevice(in.physical, {}, {}, &device); },
                     VK_ERROR_INITIALIZATION_FAILED,
                     "device profile: vkCreateDevice: VK_KHR_portability_subset is offered, "
                     "so it must be enabled");
}

TEST(Devices, PortabilityRulesHold) {
    t::LayerDevice d;
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.components.r = VK_COMPONENT_SWIZZLE_B;  // no imageViewFormatSwizzle in the profile
    VkImageView v;
    t::expectRefused([&] { return vkCreateImageView(d.device, &view, nullptr, &v); },
                     VK_ERROR_FEATURE_NOT_PRESENT,
                     "device profile: vkCreateImageView: a swizzle other than identity");
    VkEventCreateInfo event{VK_STRUCTURE_TYPE_EVENT_CREATE_INFO};
    VkEvent e;
    ASSERT_EQ(vkCreateEvent(d.device, &event, nullptr, &e), VK_SUCCESS);  // events: offered
    vkDestroyEvent(d.device, e, nullptr);
}

// Each emulated family's queue is a handle of its own (lavapipe has one queue), so validation
// tells the present family's queue from the graphics one; both submit, validation-clean.
TEST(Queues, EachFamilyHasItsOwnHandle) {
    const t::LayerInstance in(true);
    uint32_t families = 0;  // validation allows only the families the program has asked about
    vkGetPhysicalDeviceQueueFamilyProperties(in.physical, &families, nullptr);
    ASSERT_EQ(families, 2u);
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queues[2] = {{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO},
                                         {VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO}};
    for (uint32_t i = 0; i < 2; ++i) {
        queues[i].queueFamilyIndex = i;
        queues[i].queueCount = 1;
        queues[i].pQueuePriorities = &priority;
    }
    const char* extension = "VK_KHR_portability_subset";
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.queueCreateInfoCount = 2;
    info.pQueueCreateInfos = queues;
    info.enabledExtensionCount = 1;
    info.ppEnabledExtensionNames = &extension;
    VkDevice device;
    ASSERT_EQ(vkCreateDevice(in.physical, &info, nullptr, &device), VK_SUCCESS);
    VkQueue graphics, transfer;
    vkGetDeviceQueue(device, 0, 0, &graphics);
    vkGetDeviceQueue(device, 1, 0, &transfer);
    EXPECT_NE(graphics, transfer);
    for (VkQueue q : {graphics, transfer}) {
        VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        EXPECT_EQ(vkQueueSubmit(q, 1, &submit, VK_NULL_HANDLE), VK_SUCCESS);
        EXPECT_EQ(vkQueueWaitIdle(q), VK_SUCCESS);
    }
    vkDestroyDevice(device, nullptr);
    for (const std::string& m : in.messages) ADD_FAILURE() << m;
}

}  // namespace
