// The built-in programs make Vulkan graphics pipelines with the layout the reflection describes
// (set 0: binding 0 a dynamic uniform buffer, samplers at their bindings; vertex inputs at their
// locations), with the Khronos validation layer watching. Runs on whatever device the loader
// offers (lavapipe on a machine without a GPU); skipped when there is none.
#include <gtest/gtest.h>
#include <vulkan/vulkan.h>

#include <cstring>
#include <string>
#include <vector>

#include "glsl/program.hpp"
#include "support.hpp"

namespace {

// A Vulkan structure, zeroed, with its sType.
template <typename T>
T make(VkStructureType type) {
    T t{};
    t.sType = type;
    return t;
}

struct Context {
    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    bool validation = false;
    std::string deviceName;
    std::vector<std::string> messages;  // validation warnings and errors

    ~Context() {
        if (device) vkDestroyDevice(device, nullptr);
        if (messenger) {
            auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
                vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
            if (destroy) destroy(instance, messenger, nullptr);
        }
        if (instance) vkDestroyInstance(instance, nullptr);
    }
};

VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                         VkDebugUtilsMessageTypeFlagsEXT,
                                         const VkDebugUtilsMessengerCallbackDataEXT* data,
                                         void* user) {
    if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT)
        static_cast<Context*>(user)->messages.push_back(data->pMessage ? data->pMessage : "?");
    // VK_TRUE makes the layer skip an invalid call instead of passing it to the driver.
    return severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? VK_TRUE : VK_FALSE;
}

bool hasLayer(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    for (const VkLayerProperties& l : layers)
        if (std::strcmp(l.layerName, name) == 0) return true;
    return false;
}

// Empty string on success, else why the context could not be made.
std::string makeContext(Context& c) {
    auto app = make<VkApplicationInfo>(VK_STRUCTURE_TYPE_APPLICATION_INFO);
    app.pApplicationName = "crystals shader pipeline test";
    app.apiVersion = VK_API_VERSION_1_1;
    const char* layer = "VK_LAYER_KHRONOS_validation";
    const char* extension = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
    c.validation = hasLayer(layer);
    auto messengerInfo = make<VkDebugUtilsMessengerCreateInfoEXT>(
        VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT);
    messengerInfo.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                    VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
    messengerInfo.pfnUserCallback = onMessage;
    messengerInfo.pUserData = &c;

    auto info = make<VkInstanceCreateInfo>(VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO);
    info.pApplicationInfo = &app;
    if (c.validation) {
        info.enabledLayerCount = 1;
        info.ppEnabledLayerNames = &layer;
        info.enabledExtensionCount = 1;
        info.ppEnabledExtensionNames = &extension;
    }
    if (vkCreateInstance(&info, nullptr, &c.instance) != VK_SUCCESS) return "no Vulkan instance";
    if (c.validation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(c.instance, "vkCreateDebugUtilsMessengerEXT"));
        if (!create || create(c.instance, &messengerInfo, nullptr, &c.messenger) != VK_SUCCESS)
            return "no debug messenger";
    }
    uint32_t count = 0;
    vkEnumeratePhysicalDevices(c.instance, &count, nullptr);
    if (count == 0) return "no Vulkan device";
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(c.instance, &count, devices.data());
    for (VkPhysicalDevice d : devices) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(d, &p);
        if (p.apiVersion < VK_API_VERSION_1_1) continue;
        c.physical = d;
        c.deviceName = p.deviceName;
        break;
    }
    if (!c.physical) return "no Vulkan 1.1 device";
    uint32_t families = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(c.physical, &families, nullptr);
    std::vector<VkQueueFamilyProperties> props(families);
    vkGetPhysicalDeviceQueueFamilyProperties(c.physical, &families, props.data());
    uint32_t family = families;
    for (uint32_t i = 0; i < families; ++i)
        if (props[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) family = std::min(family, i);
    if (family == families) return "no graphics queue";
    const float priority = 1.0f;
    auto queue = make<VkDeviceQueueCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO);
    queue.queueFamilyIndex = family;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;
    auto deviceInfo = make<VkDeviceCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO);
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queue;
    if (vkCreateDevice(c.physical, &deviceInfo, nullptr, &c.device) != VK_SUCCESS)
        return "no Vulkan device could be created";
    return "";
}

VkFormat formatOf(glsl::UniformType t) {
    switch (t) {
        case glsl::UniformType::Float:
            return VK_FORMAT_R32_SFLOAT;
        case glsl::UniformType::Vec2:
            return VK_FORMAT_R32G32_SFLOAT;
        case glsl::UniformType::Vec3:
            return VK_FORMAT_R32G32B32_SFLOAT;
        case glsl::UniformType::Vec4:
            return VK_FORMAT_R32G32B32A32_SFLOAT;
        default:
            return VK_FORMAT_UNDEFINED;
    }
}

uint32_t bytesOf(glsl::UniformType t) {
    switch (t) {
        case glsl::UniformType::Vec2:
            return 8;
        case glsl::UniformType::Vec3:
            return 12;
        case glsl::UniformType::Vec4:
            return 16;
        default:
            return 4;
    }
}

// Creates (and destroys) a pipeline for `program` with the layout its reflection describes;
// `dropSampler` leaves the samplers out of the layout, which validation must report.
VkResult makePipeline(Context& c, const glsl::Program& program, bool dropSampler = false) {
    const glsl::Reflection& r = program.reflection;
    VkDevice d = c.device;
    auto module = [&](const std::vector<uint32_t>& code) {
        auto info = make<VkShaderModuleCreateInfo>(VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO);
        info.codeSize = code.size() * sizeof(uint32_t);
        info.pCode = code.data();
        VkShaderModule m = VK_NULL_HANDLE;
        EXPECT_EQ(vkCreateShaderModule(d, &info, nullptr, &m), VK_SUCCESS);
        return m;
    };
    VkShaderModule vs = module(program.vertexSpirv);
    VkShaderModule fs = module(program.fragmentSpirv);

    std::vector<VkDescriptorSetLayoutBinding> bindings;
    const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    if (r.uniformBlockSize > 0)
        bindings.push_back(
            {r.uniformBlockBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, stages, nullptr});
    if (!dropSampler)
        for (const glsl::Sampler& s : r.samplers)
            bindings.push_back(
                {s.binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, stages, nullptr});
    auto setInfo =
        make<VkDescriptorSetLayoutCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO);
    setInfo.bindingCount = static_cast<uint32_t>(bindings.size());
    setInfo.pBindings = bindings.data();
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateDescriptorSetLayout(d, &setInfo, nullptr, &setLayout), VK_SUCCESS);
    auto layoutInfo =
        make<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreatePipelineLayout(d, &layoutInfo, nullptr, &layout), VK_SUCCESS);

    VkAttachmentDescription color{};
    color.format = VK_FORMAT_R8G8B8A8_UNORM;
    color.samples = VK_SAMPLE_COUNT_1_BIT;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    color.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    color.finalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    VkAttachmentReference colorRef{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &colorRef;
    auto passInfo = make<VkRenderPassCreateInfo>(VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO);
    passInfo.attachmentCount = 1;
    passInfo.pAttachments = &color;
    passInfo.subpassCount = 1;
    passInfo.pSubpasses = &subpass;
    VkRenderPass pass = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateRenderPass(d, &passInfo, nullptr, &pass), VK_SUCCESS);

    VkPipelineShaderStageCreateInfo shaderStages[2]{};
    shaderStages[0] =
        make<VkPipelineShaderStageCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO);
    shaderStages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    shaderStages[0].module = vs;
    shaderStages[0].pName = "main";
    shaderStages[1] = shaderStages[0];
    shaderStages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    shaderStages[1].module = fs;

    // One interleaved buffer, attributes packed in location order.
    std::vector<VkVertexInputAttributeDescription> attributes;
    uint32_t stride = 0;
    for (const glsl::VertexInput& in : r.vertexInputs) {
        attributes.push_back({in.location, 0, formatOf(in.type), stride});
        stride += bytesOf(in.type);
    }
    const VkVertexInputBindingDescription binding{0, stride, VK_VERTEX_INPUT_RATE_VERTEX};
    auto vertexInput = make<VkPipelineVertexInputStateCreateInfo>(
        VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO);
    if (!attributes.empty()) {
        vertexInput.vertexBindingDescriptionCount = 1;
        vertexInput.pVertexBindingDescriptions = &binding;
        vertexInput.vertexAttributeDescriptionCount = static_cast<uint32_t>(attributes.size());
        vertexInput.pVertexAttributeDescriptions = attributes.data();
    }
    auto assembly = make<VkPipelineInputAssemblyStateCreateInfo>(
        VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO);
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    auto viewport = make<VkPipelineViewportStateCreateInfo>(
        VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO);
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    auto raster = make<VkPipelineRasterizationStateCreateInfo>(
        VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO);
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_NONE;
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    raster.lineWidth = 1.0f;
    auto multisample = make<VkPipelineMultisampleStateCreateInfo>(
        VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO);
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineColorBlendAttachmentState blendAttachment{};
    blendAttachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                     VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    auto blend = make<VkPipelineColorBlendStateCreateInfo>(
        VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO);
    blend.attachmentCount = 1;
    blend.pAttachments = &blendAttachment;
    const VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    auto dynamic = make<VkPipelineDynamicStateCreateInfo>(
        VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO);
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamicStates;

    auto info = make<VkGraphicsPipelineCreateInfo>(VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO);
    info.stageCount = 2;
    info.pStages = shaderStages;
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = layout;
    info.renderPass = pass;
    VkPipeline pipeline = VK_NULL_HANDLE;
    const VkResult result =
        vkCreateGraphicsPipelines(d, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);

    if (pipeline) vkDestroyPipeline(d, pipeline, nullptr);
    vkDestroyRenderPass(d, pass, nullptr);
    vkDestroyPipelineLayout(d, layout, nullptr);
    vkDestroyDescriptorSetLayout(d, setLayout, nullptr);
    vkDestroyShaderModule(d, fs, nullptr);
    vkDestroyShaderModule(d, vs, nullptr);
    return result;
}

std::string joined(const std::vector<std::string>& messages) {
    std::string out;
    for (const std::string& m : messages) out += m + "\n";
    return out;
}

TEST(Pipelines, BuiltinProgramsMakeValidPipelines) {
    Context c;
    const std::string problem = makeContext(c);
    if (!problem.empty()) GTEST_SKIP() << problem;
    std::cout << "device: " << c.deviceName
              << (c.validation ? ", with validation" : ", WITHOUT validation layer") << "\n";
    const std::pair<const char*, const char*> programs[] = {
        {"scene/crystal.vert", "scene/crystal.frag"}, {"scene/skybox.vert", "scene/skybox.frag"},
        {"post/fullscreen.vert", "post/copy.frag"},   {"post/fullscreen.vert", "post/invert.frag"},
        {"post/fullscreen.vert", "post/blur.frag"},
    };
    for (const auto& [vert, frag] : programs) {
        const glsl::Program p = glsl::compileProgram(shader_test::builtinSource(vert),
                                                     shader_test::builtinSource(frag));
        c.messages.clear();
        EXPECT_EQ(makePipeline(c, p), VK_SUCCESS) << frag;
        EXPECT_TRUE(c.messages.empty()) << frag << ":\n" << joined(c.messages);
    }
}

TEST(Pipelines, GeneratorEffectWithAnUnusedSampler) {
    // screenTexture is declared but never sampled: it is not in the reflection, the layout has
    // only the uniform block, and the pipeline is valid.
    Context c;
    const std::string problem = makeContext(c);
    if (!problem.empty()) GTEST_SKIP() << problem;
    const glsl::Program p = glsl::compileProgram(shader_test::builtinSource("post/fullscreen.vert"),
                                                 {"test/generator.frag", R"(#version 330 core
in vec2 TexCoords;
uniform sampler2D screenTexture;
uniform float time;
out vec4 FragColor;
void main() { FragColor = vec4(TexCoords, 0.5 + 0.5 * sin(time), 1.0); }
)"});
    ASSERT_TRUE(p.reflection.samplers.empty());
    EXPECT_EQ(makePipeline(c, p), VK_SUCCESS);
    EXPECT_TRUE(c.messages.empty()) << joined(c.messages);
}

TEST(Pipelines, ValidationNoticesAMissingSampler) {
    // Proves the test above can fail: the skybox sampler left out of the layout is reported.
    Context c;
    const std::string problem = makeContext(c);
    if (!problem.empty()) GTEST_SKIP() << problem;
    if (!c.validation) GTEST_SKIP() << "no validation layer";
    const glsl::Program p = glsl::compileProgram(shader_test::builtinSource("scene/skybox.vert"),
                                                 shader_test::builtinSource("scene/skybox.frag"));
    EXPECT_NE(makePipeline(c, p, /*dropSampler=*/true), VK_SUCCESS);
    ASSERT_FALSE(c.messages.empty());
    const std::string all = joined(c.messages);
    EXPECT_NE(all.find("Binding 1"), std::string::npos) << all;
}

}  // namespace
