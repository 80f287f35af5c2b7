// The profile's names for the fields of VkPhysicalDeviceLimits, VkPhysicalDeviceFeatures and
// VkPhysicalDevicePortabilitySubsetFeaturesKHR (the .inc lists are generated from the headers).
#include <cstddef>
#include <cstring>

#include "profile.hpp"

namespace device_profile {
namespace {

enum class Kind { U32, I32, F32, U64, SIZE };

struct LimitField {
    const char* name;
    size_t offset;
    Kind kind;
    size_t count;
};

constexpr LimitField kLimits[] = {
#define LIMIT(name, kind, count) {#name, offsetof(VkPhysicalDeviceLimits, name), Kind::kind, count},
#include "limit_fields.inc"
#undef LIMIT
};

constexpr const char* kFeatures[] = {
#define FEATURE(name) #name,
#include "feature_fields.inc"
#undef FEATURE
};

template <typename T>
void store(unsigned char* base, size_t i, double v) {
    reinterpret_cast<T*>(base)[i] = static_cast<T>(v);
}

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
        for (size_t i = 0; i < f.count; ++i) {
            const double v = setting.values[i];
            switch (f.kind) {
                case Kind::U32:
                    store<uint32_t>(base, i, v);
                    break;
                case Kind::I32:
                    store<int32_t>(base, i, v);
                    break;
                case Kind::F32:
                    store<float>(base, i, v);
                    break;
                case Kind::U64:
                    store<uint64_t>(base, i, v);
                    break;
                case Kind::SIZE:
                    store<size_t>(base, i, v);
                    break;
            }
        }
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
