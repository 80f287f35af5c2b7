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

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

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

TEST(Memory, TypesAreTranslatedToTheDriversOne) {
    t::LayerDevice d;
    const VkDeviceMemory memory = d.allocate(3, 4096);  // lavapipe has one type, index 0
    const VkBuffer buffer = d.buffer(4096, memory);
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(d.device, buffer, &req);
    EXPECT_EQ(req.memoryTypeBits, 0xfu);
    vkDestroyBuffer(d.device, buffer, nullptr);
    vkFreeMemory(d.device, memory, nullptr);
}

TEST(Memory, MappingATypeThatIsNotHostVisibleFails) {
    t::LayerDevice d;
    const VkDeviceMemory memory = d.allocate(0, 4096);
    void* data = nullptr;
    VkResult r = VK_SUCCESS;
    const std::string err =
        t::layerStderr([&] { r = vkMapMemory(d.device, memory, 0, VK_WHOLE_SIZE, 0, &data); });
    EXPECT_EQ(r, VK_ERROR_MEMORY_MAP_FAILED);
    EXPECT_TRUE(has(err, "device profile: vkMapMemory: memory type 0 is not HOST_VISIBLE")) << err;
    vkFreeMemory(d.device, memory, nullptr);
}

TEST(Memory, AHeapHoldsNoMoreThanItsSize) {
    t::LayerDevice d;
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = 2 << 20;  // heap 1 has 1 MiB
    info.memoryTypeIndex = 2;
    VkDeviceMemory memory;
    VkResult r = VK_SUCCESS;
    const std::string err =
        t::layerStderr([&] { r = vkAllocateMemory(d.device, &info, nullptr, &memory); });
    EXPECT_EQ(r, VK_ERROR_OUT_OF_DEVICE_MEMORY);
    EXPECT_TRUE(has(err, "device profile: vkAllocateMemory: heap 1")) << err;
}

TEST(Memory, NonCoherentWritesMustBeFlushedBeforeASubmission) {
    t::LayerDevice d;
    const VkDeviceMemory memory = d.allocate(1, 4096);
    void* data = nullptr;
    ASSERT_EQ(vkMapMemory(d.device, memory, 0, VK_WHOLE_SIZE, 0, &data), VK_SUCCESS);
    std::memset(data, 7, 100);
    VkResult r = VK_SUCCESS;
    std::string err = t::layerStderr([&] { r = d.submit(); });
    EXPECT_EQ(r, VK_ERROR_VALIDATION_FAILED_EXT);
    EXPECT_TRUE(has(err, "device profile: vkQueueSubmit: memory type 1 is not HOST_COHERENT"))
        << err;

    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE, nullptr, memory, 64, 256};
    err = t::layerStderr([&] { r = vkFlushMappedMemoryRanges(d.device, 1, &range); });
    EXPECT_EQ(r, VK_ERROR_VALIDATION_FAILED_EXT);
    EXPECT_TRUE(has(err,
                    "vkFlushMappedMemoryRanges: offset 64 is not a multiple of "
                    "nonCoherentAtomSize 256"))
        << err;
    range.offset = 0;
    range.size = 100;
    err = t::layerStderr([&] { r = vkFlushMappedMemoryRanges(d.device, 1, &range); });
    EXPECT_EQ(r, VK_ERROR_VALIDATION_FAILED_EXT);
    EXPECT_TRUE(has(err, "size 100 is not a multiple of nonCoherentAtomSize 256")) << err;
    range.size = 256;
    EXPECT_EQ(vkFlushMappedMemoryRanges(d.device, 1, &range), VK_SUCCESS);
    EXPECT_EQ(d.submit(), VK_SUCCESS);
    vkUnmapMemory(d.device, memory);
    vkFreeMemory(d.device, memory, nullptr);
}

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
    VkResult r = VK_SUCCESS;
    const std::string err =
        t::layerStderr([&] { r = vkCreateImage(d.device, &info, nullptr, &img); });
    EXPECT_EQ(r, VK_ERROR_FORMAT_NOT_SUPPORTED);
    EXPECT_TRUE(has(err,
                    "device profile: vkCreateImage: format 37: COLOR_ATTACHMENT usage needs "
                    "FORMAT_FEATURE_COLOR_ATTACHMENT"))
        << err;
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
    VkResult r = VK_SUCCESS;
    const std::string err =
        t::layerStderr([&] { r = vkCreateImage(d.device, &info, nullptr, &img); });
    EXPECT_EQ(r, VK_ERROR_FORMAT_NOT_SUPPORTED);
    EXPECT_TRUE(has(err, "device profile: vkCreateImage: 2 samples are above the limits")) << err;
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
    std::string err;
    wide.wideLines = VK_TRUE;
    err = t::layerStderr(
        [&] { r = t::createDevice(in.physical, {"VK_KHR_portability_subset"}, wide, &device); });
    EXPECT_EQ(r, VK_ERROR_FEATURE_NOT_PRESENT);
    EXPECT_TRUE(has(err,
                    "device profile: vkCreateDevice: feature wideLines is enabled but the "
                    "device does not offer it"))
        << err;
}

TEST(Devices, ThePortabilitySubsetMustBeEnabled) {
    const t::LayerInstance in(false);
    VkDevice device;
    VkResult r = VK_SUCCESS;
    const std::string err =
        t::layerStderr([&] { r = t::createDevice(in.physical, {}, {}, &device); });
    EXPECT_EQ(r, VK_ERROR_INITIALIZATION_FAILED);
    EXPECT_TRUE(has(err,
                    "device profile: vkCreateDevice: VK_KHR_portability_subset is offered, "
                    "so it must be enabled"))
        << err;
}

TEST(Devices, PortabilityRulesHold) {
    t::LayerDevice d;
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.components.r = VK_COMPONENT_SWIZZLE_B;  // no imageViewFormatSwizzle in the profile
    VkImageView v;
    VkResult r = VK_SUCCESS;
    const std::string err =
        t::layerStderr([&] { r = vkCreateImageView(d.device, &view, nullptr, &v); });
    EXPECT_EQ(r, VK_ERROR_FEATURE_NOT_PRESENT);
    EXPECT_TRUE(has(err, "device profile: vkCreateImageView: a swizzle other than identity"))
        << err;
    VkEventCreateInfo event{VK_STRUCTURE_TYPE_EVENT_CREATE_INFO};
    VkEvent e;
    ASSERT_EQ(vkCreateEvent(d.device, &event, nullptr, &e), VK_SUCCESS);  // events: offered
    vkDestroyEvent(d.device, e, nullptr);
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

}  // namespace

namespace {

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

}  // namespace

namespace {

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

namespace {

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
