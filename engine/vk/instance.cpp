#include "vk/instance.hpp"

#include <algorithm>
#include <cstring>
#include <iterator>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/non_copyable.hpp"
#include "vk/check.hpp"
#include "vk/validation_allowlist.hpp"

namespace crystals::vk {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data,
                                              void* user) {
    auto* counter = static_cast<Instance::Counter*>(user);
    std::string text = std::string("vulkan: ") + (data->pMessage ? data->pMessage : "");
    const AllowedMessage* allowed =
        severity < VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT && data->pMessageIdName
            ? findAllowedMessage(data->pMessageIdName)
            : nullptr;
    if (allowed) {
        counter->log->debug(text + " (allowed: " + std::string(allowed->reason) + ")");
    } else if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
        ++counter->report->messages;
        counter->log->write(severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT
                                ? LogLevel::Error
                                : LogLevel::Warning,
                            text);
    } else {
        counter->log->debug(text);
    }
    return VK_FALSE;
}

bool hasLayer(const char* name) {
    uint32_t count = 0;
    VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
    std::vector<VkLayerProperties> layers(count);
    VK_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
    return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& l) {
        return std::strcmp(l.layerName, name) == 0;
    });
}

// The instance extensions of the loader and drivers (layer nullptr) or of one layer.
std::vector<VkExtensionProperties> instanceExtensions(const char* layer = nullptr) {
    uint32_t count = 0;
    VK_CHECK(vkEnumerateInstanceExtensionProperties(layer, &count, nullptr));
    std::vector<VkExtensionProperties> extensions(count);
    VK_CHECK(vkEnumerateInstanceExtensionProperties(layer, &count, extensions.data()));
    return extensions;
}

bool contains(const std::vector<VkExtensionProperties>& extensions, const char* name) {
    return std::any_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& e) {
        return std::strcmp(e.extensionName, name) == 0;
    });
}

void requireLoaderVersion() {
    uint32_t version = VK_API_VERSION_1_0;  // a 1.0 loader lacks vkEnumerateInstanceVersion
    if (vkEnumerateInstanceVersion) VK_CHECK(vkEnumerateInstanceVersion(&version));
    if (version < VK_API_VERSION_1_1) {
        throw Error("the Vulkan loader offers version " +
                    std::to_string(VK_API_VERSION_MAJOR(version)) + "." +
                    std::to_string(VK_API_VERSION_MINOR(version)) +
                    "; crystals needs Vulkan 1.1 (update libvulkan1)");
    }
}

// What vkCreateInstance is asked for: the configuration's extensions, portability enumeration
// where offered, and the validation layer with its extensions when asked.
struct InstanceRequest {
    std::vector<const char*> extensions;
    std::vector<const char*> layers;
    VkInstanceCreateFlags flags = 0;
    bool layerSettings = false;  // validation configured by VK_EXT_layer_settings
};

// How the layer is told what to check: VK_EXT_layer_settings where it offers it (1.3.261 on;
// VK_EXT_validation_features is deprecated by it), else VK_EXT_validation_features (the
// 1.3.239 layer of Debian 12). Headers older than the extension know only the second.
void requestValidationSettings(InstanceRequest& request) {
    const auto offered = instanceExtensions(kValidationLayer);
#ifdef VK_EXT_layer_settings
    if (contains(offered, VK_EXT_LAYER_SETTINGS_EXTENSION_NAME)) {
        request.extensions.push_back(VK_EXT_LAYER_SETTINGS_EXTENSION_NAME);
        request.layerSettings = true;
        return;
    }
#endif
    if (!contains(offered, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME))
        throw ValidationUnavailable(
            "the Khronos validation layer lacks " VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME
            " (synchronization validation and best practices)");
    request.extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
}

void requestValidation(const std::vector<VkExtensionProperties>& available,
                       InstanceRequest& request) {
    if (!hasLayer(kValidationLayer))
        throw ValidationUnavailable(
            "the Khronos validation layer is not installed (Debian package "
            "vulkan-validationlayers)");
    if (!contains(available, VK_EXT_DEBUG_UTILS_EXTENSION_NAME))
        throw ValidationUnavailable("the loader lacks " VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    request.layers.push_back(kValidationLayer);
    request.extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    requestValidationSettings(request);
}

// Validation at its strictest, chained into VkInstanceCreateInfo: core checks plus
// synchronization validation (hazards between commands) and best practices (docs/validation.md
// lists the warnings allowed, and why), then the messenger, so that instance creation and
// destruction are validated too. Filled in place: the chain points into it.
struct ValidationChain : NonMovable {
    VkDebugUtilsMessengerCreateInfoEXT messenger;
    VkValidationFeatureEnableEXT enables[2] = {
        VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT,
        VK_VALIDATION_FEATURE_ENABLE_BEST_PRACTICES_EXT};
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
#ifdef VK_EXT_layer_settings
    VkBool32 on = VK_TRUE;
    VkLayerSettingEXT settings[2] = {
        {kValidationLayer, "validate_sync", VK_LAYER_SETTING_TYPE_BOOL32_EXT, 1, &on},
        {kValidationLayer, "validate_best_practices", VK_LAYER_SETTING_TYPE_BOOL32_EXT, 1, &on}};
    VkLayerSettingsCreateInfoEXT layerSettings{VK_STRUCTURE_TYPE_LAYER_SETTINGS_CREATE_INFO_EXT};
#endif

    explicit ValidationChain(const VkDebugUtilsMessengerCreateInfoEXT& info) : messenger(info) {}

    // The chain's head for `request`.
    const void* head(const InstanceRequest& request) {
#ifdef VK_EXT_layer_settings
        if (request.layerSettings) {
            layerSettings.settingCount = static_cast<uint32_t>(std::size(settings));
            layerSettings.pSettings = settings;
            layerSettings.pNext = &messenger;
            return &layerSettings;
        }
#endif
        (void)request;
        features.enabledValidationFeatureCount = static_cast<uint32_t>(std::size(enables));
        features.pEnabledValidationFeatures = enables;
        features.pNext = &messenger;
        return &features;
    }
};

InstanceRequest instanceRequest(const InstanceConfig& config) {
    const auto available = instanceExtensions();
    InstanceRequest request;
    for (const auto& name : config.extensions) {
        if (!contains(available, name.c_str()))
            throw Error("the Vulkan loader lacks the instance extension " + name);
        request.extensions.push_back(name.c_str());
    }
    // Portability drivers (MoltenVK) are listed only when the application asks for them.
    if (contains(available, VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME)) {
        request.extensions.push_back(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME);
        request.flags |= VK_INSTANCE_CREATE_ENUMERATE_PORTABILITY_BIT_KHR;
    }
    if (config.validation) requestValidation(available, request);
    return request;
}

VkDebugUtilsMessengerCreateInfoEXT messengerCreateInfo(Instance::Counter* counter) {
    VkDebugUtilsMessengerCreateInfoEXT info{
        VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_VERBOSE_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = onDebugMessage;
    info.pUserData = counter;
    return info;
}

}  // namespace

Instance::Instance(const InstanceConfig& config, const Log& log, ValidationReport& report)
    : counter_(std::make_unique<Counter>(Counter{&log, &report})) {
    loadLoader();
    requireLoaderVersion();
    const InstanceRequest request = instanceRequest(config);
    const VkDebugUtilsMessengerCreateInfoEXT messengerInfo = messengerCreateInfo(counter_.get());

    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "crystals";
    app.pEngineName = "crystals";
    app.apiVersion = VK_API_VERSION_1_1;

    ValidationChain chain(messengerInfo);

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pNext = config.validation ? chain.head(request) : nullptr;
    info.flags = request.flags;
    info.pApplicationInfo = &app;
    info.enabledLayerCount = static_cast<uint32_t>(request.layers.size());
    info.ppEnabledLayerNames = request.layers.data();
    info.enabledExtensionCount = static_cast<uint32_t>(request.extensions.size());
    info.ppEnabledExtensionNames = request.extensions.data();
    VkInstance instance;
    VkResult result = vkCreateInstance(&info, nullptr, &instance);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER)
        throw Error(
            "no Vulkan driver found (vkCreateInstance: VK_ERROR_INCOMPATIBLE_DRIVER): install a "
            "driver, e.g. the mesa-vulkan-drivers package for lavapipe");
    VK_CHECK(result);
    // Instance level only: the device's entry points come from the device itself once it
    // exists (volkLoadDevice), bypassing the loader's dispatch. Loaded before the instance is
    // owned, since vkDestroyInstance is one of them.
    volkLoadInstanceOnly(instance);
    instance_ = UniqueInstance(instance);

    if (config.validation) {
        VkDebugUtilsMessengerEXT messenger;
        VK_CHECK(vkCreateDebugUtilsMessengerEXT(instance_, &messengerInfo, nullptr, &messenger));
        messenger_ = UniqueDebugMessenger(instance_, messenger);
    }
}

}  // namespace crystals::vk
