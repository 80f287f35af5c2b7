// VK_LAYER_CRYSTALS_device_profile on real lavapipe with layer_test.profile: what it tells the
// application, what it refuses (each refusal a VkResult and one stderr line naming the call and
// the rule), and that the validation layer above it checks against the emulated device.
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "layer_fixture.hpp"
#include "support/temp_dir.hpp"

namespace t = crystals::test;

namespace {

using crystals::test::has;

TEST(Properties, AreTheProfiles) {
    const t::LayerInstance in(false);
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 p{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
    vkGetPhysicalDeviceProperties2(in.physical, &p);
    EXPECT_EQ(p.properties.vendorID, 0x1234u);
    EXPECT_EQ(p.properties.deviceID, 0x5678u);
    EXPECT_EQ(p.properties.deviceType, VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
    EXPECT_EQ(p.properties.apiVersion, VK_MAKE_API_VERSION(0, 1, 1, 0));
    EXPECT_EQ(p.properties.driverVersion, 42u);
    EXPECT_EQ(p.properties.pipelineCacheUUID[15], 0x0f);
    EXPECT_EQ(p.properties.limits.nonCoherentAtomSize, 256u);
    EXPECT_EQ(p.properties.limits.maxImageDimension2D, 4096u);
    EXPECT_EQ(p.properties.limits.framebufferColorSampleCounts, 5u);
    EXPECT_STREQ(driver.driverName, "Test Driver");
}

TEST(Properties, FeaturesExtensionsFormatsMemoryQueues) {
    const t::LayerInstance in(false);
    VkPhysicalDeviceFeatures f;
    vkGetPhysicalDeviceFeatures(in.physical, &f);
    EXPECT_TRUE(f.samplerAnisotropy);
    EXPECT_FALSE(f.wideLines);  // lavapipe has it; the profile does not
    uint32_t count = 0;
    vkEnumerateDeviceExtensionProperties(in.physical, nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> ext(count);
    vkEnumerateDeviceExtensionProperties(in.physical, nullptr, &count, ext.data());
    ASSERT_EQ(count, 3u);
    EXPECT_STREQ(ext[2].extensionName, "VK_KHR_swapchain");
    VkFormatProperties rgba, d16;
    vkGetPhysicalDeviceFormatProperties(in.physical, VK_FORMAT_R8G8B8A8_UNORM, &rgba);
    vkGetPhysicalDeviceFormatProperties(in.physical, VK_FORMAT_D16_UNORM, &d16);
    EXPECT_EQ(rgba.optimalTilingFeatures,
              VkFormatFeatureFlags(VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT));
    EXPECT_EQ(d16.optimalTilingFeatures, 0u);  // not in the profile
    VkPhysicalDeviceMemoryProperties m;
    vkGetPhysicalDeviceMemoryProperties(in.physical, &m);
    EXPECT_EQ(m.memoryTypeCount, 4u);
    EXPECT_EQ(m.memoryTypes[1].propertyFlags,
              VkMemoryPropertyFlags(VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT));
    vkGetPhysicalDeviceQueueFamilyProperties(in.physical, &count, nullptr);
    EXPECT_EQ(count, 2u);
}

// The validation layer lies above the profile layer: it judges the program by the emulated
// device, so mapping memory of the profile's device-local type is its error too.
TEST(Validation, SeesTheEmulatedDevice) {
    t::LayerDevice d(true);
    const VkDeviceMemory memory = d.allocate(0, 4096);
    void* data = nullptr;
    vkMapMemory(d.device, memory, 0, VK_WHOLE_SIZE, 0, &data);
    bool found = false;
    for (const std::string& m : d.instance.messages)
        found = found || has(m, "VUID-vkMapMemory-memory-00682");
    EXPECT_TRUE(found) << "validation did not see memory type 0 as device-local only";
    vkFreeMemory(d.device, memory, nullptr);
}

// A profile the layer cannot read fails vkCreateInstance with the file, line and rule. In a
// fresh process ("threadsafe" death tests re-execute the test): the layer reads its profile once.
TEST(ProfileFile, ABadLineFailsInstanceCreationNamingIt) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const t::TempDir dir;
    const std::string path = (dir.path() / "bad.profile").string();
    {
        std::ofstream out(path);
        out << "name Bad\nlimit maxImageDimension2D lots\n";
    }
    EXPECT_EXIT(
        {
            setenv("CRYSTALS_DEVICE_PROFILE", path.c_str(), 1);
            const char* layer = "VK_LAYER_CRYSTALS_device_profile";
            VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
            info.enabledLayerCount = 1;
            info.ppEnabledLayerNames = &layer;
            VkInstance instance;
            std::exit(vkCreateInstance(&info, nullptr, &instance) == VK_ERROR_INITIALIZATION_FAILED
                          ? 0
                          : 1);
        },
        testing::ExitedWithCode(0),
        "device profile: vkCreateInstance: .*bad.profile:2: limit: \"lots\" is not a number");
}

// The pipeline cache's header names the emulated device (vendor 0x1234, device 0x5678, the
// profile's UUID), and data with that header goes back to the driver as its own.
TEST(PipelineCache, HeaderIsTheEmulatedDevices) {
    t::LayerDevice d;
    VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    VkPipelineCache cache;
    ASSERT_EQ(vkCreatePipelineCache(d.device, &info, nullptr, &cache), VK_SUCCESS);
    size_t size = 0;
    ASSERT_EQ(vkGetPipelineCacheData(d.device, cache, &size, nullptr), VK_SUCCESS);
    ASSERT_GE(size, 32u);
    std::vector<unsigned char> data(size);
    ASSERT_EQ(vkGetPipelineCacheData(d.device, cache, &size, data.data()), VK_SUCCESS);
    vkDestroyPipelineCache(d.device, cache, nullptr);
    uint32_t vendor = 0, device = 0;
    std::memcpy(&vendor, data.data() + 8, 4);
    std::memcpy(&device, data.data() + 12, 4);
    EXPECT_EQ(vendor, 0x1234u);
    EXPECT_EQ(device, 0x5678u);
    for (int i = 0; i < 16; ++i) EXPECT_EQ(data[16 + i], i) << "UUID byte " << i;
    info.initialDataSize = data.size();
    info.pInitialData = data.data();
    ASSERT_EQ(vkCreatePipelineCache(d.device, &info, nullptr, &cache), VK_SUCCESS);
    vkDestroyPipelineCache(d.device, cache, nullptr);
}

}  // namespace
