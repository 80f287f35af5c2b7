#include "assets/asset_source.hpp"

#include "assets/asset_names.hpp"
#include "core/error.hpp"
#include "res/embedded/crystals_assets.hpp"

namespace crystals {

AssetSource::AssetSource(const std::optional<std::string>& overridePath)
    : embedded_(res::Archive::view(res::embedded::crystals_assets(), "embedded assets")) {
    if (overridePath) {
        try {
            override_.emplace(res::Archive::read(*overridePath, kMaxOverrideBytes));
            if (override_->hasChecksums()) override_->verify();
        } catch (const res::Error& e) {
            throw Error(e.what());
        }
        checkAssetNames(*override_, embedded_);
    }
}

std::span<const std::byte> AssetSource::get(std::string_view name) const {
    if (override_)
        if (const auto* entry = override_->find(name)) return entry->data;
    if (const auto* entry = embedded_.find(name)) return entry->data;
    throw Error("asset \"" + std::string(name) + "\" is missing from the " +
                (override_ ? "archive " + override_->label() + " and the " : std::string()) +
                "embedded assets");
}

const std::string& AssetSource::origin(std::string_view name) const {
    if (override_ && override_->find(name)) return override_->label();
    return embedded_.label();
}

std::string_view asText(std::span<const std::byte> bytes) {
    return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

}  // namespace crystals
