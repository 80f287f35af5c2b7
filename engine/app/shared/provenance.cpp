#include "app/shared/provenance.hpp"

#include <array>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "cli/options.hpp"
#include "files/error.hpp"
#include "files/read.hpp"
#include "vk/driver_identity.hpp"

#ifndef CRYSTALS_VERSION
#define CRYSTALS_VERSION "unknown"
#endif

namespace crystals {
namespace {

// An effect file or an archive as its name and a digest of its bytes (FNV-1a, 64 bits): the
// same file in another folder is the same field, a changed one is not.
std::string fileIdentity(const std::string& path) {
    const std::string name = std::filesystem::path(path).filename().string();
    try {
        uint64_t hash = 0xcbf29ce484222325ull;
        for (std::byte b : files::readRegularFile(path, uint64_t{1} << 30))
            hash = (hash ^ uint64_t(b)) * 0x100000001b3ull;
        char text[40];
        std::snprintf(text, sizeof text, " (fnv1a64 %016llx)",
                      static_cast<unsigned long long>(hash));
        return name + text;
    } catch (const files::Error&) {
        return name + " (unreadable)";
    }
}

std::string shortest(float value) {
    std::array<char, 32> text{};
    const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
    return std::string(text.data(), result.ptr);
}

std::string joined(const std::vector<std::string>& parts, const char* separator) {
    std::string text;
    for (const std::string& p : parts) text.append(text.empty() ? "" : separator).append(p);
    return text.empty() ? "none" : text;
}

std::string chainText(const Options& o) {
    std::vector<std::string> parts;
    for (const EffectEntry& e : o.chain)
        parts.push_back(e.kind == EffectEntry::Kind::Named ? e.value : fileIdentity(e.value));
    return joined(parts, ",");
}

std::string eventsText(const Options& o) {
    std::vector<std::string> parts;
    for (const KeyEvent& e : o.events)
        parts.push_back(std::string(1, e.key) + "@" + std::to_string(e.frame));
    return joined(parts, ",");
}

std::string uniformsText(const Options& o) {
    std::vector<std::string> parts;
    for (const UniformSetting& u : o.uniforms) parts.push_back(u.text);
    return joined(parts, " ");
}

std::string cameraText(const Options& o) {
    if (!o.camera) return "default";
    const auto v = [](glm::vec3 p) {
        return shortest(p.x) + "," + shortest(p.y) + "," + shortest(p.z);
    };
    return v(o.camera->position) + ":" + v(o.camera->direction);
}

std::string versionText(uint32_t v) {
    char text[48];
    std::snprintf(text, sizeof text, "%u.%u.%u (0x%x)", VK_API_VERSION_MAJOR(v),
                  VK_API_VERSION_MINOR(v), VK_API_VERSION_PATCH(v), v);
    return text;
}

// What llvmpipe's code generation follows: the features of this CPU it may use, and the
// variables that override them (docs/compare.md#what-lavapipes-output-depends-on).
void addCpuFields(std::vector<PngTextField>& fields) {
    std::string features;
#if defined(__x86_64__) || defined(__i386__)
    const std::pair<const char*, bool> known[] = {
        {"sse4.1", __builtin_cpu_supports("sse4.1")},   {"avx", __builtin_cpu_supports("avx")},
        {"avx2", __builtin_cpu_supports("avx2")},       {"fma", __builtin_cpu_supports("fma")},
        {"avx512f", __builtin_cpu_supports("avx512f")},
    };
    for (const auto& [name, has] : known)
        if (has) features.append(features.empty() ? "" : " ").append(name);
#endif
    fields.push_back({"crystals.cpu-features", features.empty() ? "unknown" : features});
    for (const char* variable : {"GALLIUM_OVERRIDE_CPU_CAPS", "LP_NATIVE_VECTOR_WIDTH"})
        if (const char* value = std::getenv(variable); value && *value)
            fields.push_back({std::string("crystals.") + variable, value});
}

}  // namespace

std::string softwareName() {
    return "crystals " CRYSTALS_VERSION;
}

std::vector<PngTextField> provenanceFields(const Options& o, const vk::GpuInfo& gpu,
                                           uint32_t samples) {
    std::vector<PngTextField> fields = {
        {"Software", softwareName()},
        {"crystals.events", eventsText(o)},
        {"crystals.effects", chainText(o)},
        {"crystals.uniforms", uniformsText(o)},
        {"crystals.camera", cameraText(o)},
        {"crystals.fov", shortest(o.fovDegrees)},
        {"crystals.msaa", std::to_string(samples)},
        {"crystals.overlay", o.overlay ? "on" : "off"},
        {"crystals.assets", o.assets ? fileIdentity(*o.assets) : "built-in"},
    };
    if (o.shaderDir) fields.push_back({"crystals.shader-dir", "programs compiled from a folder"});
    const vk::DriverIdentity driver = vk::driverIdentity(gpu);
    fields.push_back({"crystals.device", gpu.properties.deviceName});
    fields.push_back({"crystals.device-type", vk::deviceTypeName(gpu.properties.deviceType)});
    fields.push_back(
        {"crystals.driver", driver.name.empty() ? "unknown" : driver.name + ": " + driver.info});
    fields.push_back({"crystals.driver-version", versionText(gpu.properties.driverVersion)});
    fields.push_back({"crystals.vulkan", versionText(gpu.properties.apiVersion)});
    if (gpu.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU) addCpuFields(fields);
    return fields;
}

std::vector<PngTextField> frameFields(const std::vector<PngTextField>& base, uint32_t frame,
                                      uint32_t width, uint32_t height) {
    std::vector<PngTextField> fields = base;
    fields.push_back({"crystals.frame", std::to_string(frame)});
    fields.push_back({"crystals.size", std::to_string(width) + "x" + std::to_string(height)});
    return fields;
}

}  // namespace crystals
