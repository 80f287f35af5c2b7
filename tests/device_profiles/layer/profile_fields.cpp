// The profile's names for the fields of VkPhysicalDeviceLimits, VkPhysicalDeviceFeatures and
// VkPhysicalDevicePortabilitySubsetFeaturesKHR (the .inc lists are generated from the headers).
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "profile.hpp"

namespace device_profile {
namespace {

template <typename T>
void store(unsigned char* base, size_t i, double v) {
    reinterpret_cast<T*>(base)[i] = static_cast<T>(v);
}

// Element i of a field at `base`, set to `v` as the field's C type holds it; one per kind of
// limit_fields.inc.
using Store = void (*)(unsigned char* base, size_t i, double v);
constexpr Store kStoreU32 = store<uint32_t>, kStoreI32 = store<int32_t>, kStoreF32 = store<float>,
                kStoreU64 = store<uint64_t>, kStoreSIZE = store<size_t>;

struct LimitField {
    const char* name;
    size_t offset;
    Store store;
    size_t count;
};

constexpr LimitField kLimits[] = {
#define LIMIT(name, kind, count) \
    {#name, offsetof(VkPhysicalDeviceLimits, name), kStore##kind, count},
#include "limit_fields.inc"
#undef LIMIT
};

constexpr const char* kFeatures[] = {
#define FEATURE(name) #name,
#include "feature_fields.inc"
#undef FEATURE
};

}  // namespace

int featureIndex(const std::string& name) {
    for (size_t i = 0; i < std::size(kFeatures); ++i)
        if (name == kFeatures[i]) return static_cast<int>(i);
    return -1;
}

const char* featureName(int index) {
    return index >= 0 && size_t(index) < std::size(kFeatures) ? kFeatures[index] : "?";
}

bool applyLimit(VkPhysicalDeviceLimits& limits, const LimitSetting& setting) {
    for (const LimitField& f : kLimits) {
        if (setting.name != f.name) continue;
        if (setting.values.size() != f.count) return false;
        auto* base = reinterpret_cast<unsigned char*>(&limits) + f.offset;
        for (size_t i = 0; i < f.count; ++i) f.store(base, i, setting.values[i]);
        return true;
    }
    return false;
}

VkBool32* portabilityFeature(VkPhysicalDevicePortabilitySubsetFeaturesKHR& f,
                             const std::string& name) {
#define PORTABILITY(field) \
    if (name == #field) return &f.field;
    PORTABILITY(constantAlphaColorBlendFactors)
    PORTABILITY(events)
    PORTABILITY(imageViewFormatReinterpretation)
    PORTABILITY(imageViewFormatSwizzle)
    PORTABILITY(imageView2DOn3DImage)
    PORTABILITY(multisampleArrayImage)
    PORTABILITY(mutableComparisonSamplers)
    PORTABILITY(pointPolygons)
    PORTABILITY(samplerMipLodBias)
    PORTABILITY(separateStencilMaskRef)
    PORTABILITY(shaderSampleRateInterpolationFunctions)
    PORTABILITY(tessellationIsolines)
    PORTABILITY(tessellationPointMode)
    PORTABILITY(triangleFans)
    PORTABILITY(vertexAttributeAccessBeyondStride)
#undef PORTABILITY
    return nullptr;
}

}  // namespace device_profile
