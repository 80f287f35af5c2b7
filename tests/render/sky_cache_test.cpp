// The sky cache's choice per frame (render/passes/sky_cache): drawn as before until a sky comes
// twice in a row, then built once and reused while it stays the same; any change draws it again.
#include "render/passes/sky_cache.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using crystals::SkyCache;
using Use = SkyCache::Use;

std::vector<std::byte> key(std::initializer_list<int> values) {
    std::vector<std::byte> out;
    for (int v : values) out.push_back(std::byte(v));
    return out;
}

std::vector<Use> uses(SkyCache& cache, const std::vector<std::vector<std::byte>>& keys) {
    std::vector<Use> out;
    for (const auto& k : keys) out.push_back(cache.next(k));
    return out;
}

TEST(SkyCache, BuiltOnTheSecondFrameOfASkyThenReused) {
    SkyCache cache;
    const auto a = key({1, 2, 3});
    EXPECT_EQ(uses(cache, {a, a, a, a}),
              (std::vector<Use>{Use::Draw, Use::Build, Use::Reuse, Use::Reuse}));
}

TEST(SkyCache, ASkyChangingEveryFrameIsNeverCached) {
    SkyCache cache;
    EXPECT_EQ(uses(cache, {key({1}), key({2}), key({3}), key({1})}),
              (std::vector<Use>{Use::Draw, Use::Draw, Use::Draw, Use::Draw}));
}

TEST(SkyCache, AChangedSkyIsDrawnThenCachedAnew) {
    SkyCache cache;
    const auto a = key({1, 2}), b = key({1, 3});
    EXPECT_EQ(
        uses(cache, {a, a, b, b, b, a}),
        (std::vector<Use>{Use::Draw, Use::Build, Use::Draw, Use::Build, Use::Reuse, Use::Draw}));
}

TEST(SkyCache, KeysOfDifferentLengthsDiffer) {
    SkyCache cache;
    EXPECT_EQ(uses(cache, {key({1, 2}), key({1, 2, 0}), key({1, 2, 0}), key({1, 2})}),
              (std::vector<Use>{Use::Draw, Use::Draw, Use::Build, Use::Draw}));
}

TEST(SkyCache, InvalidatedCacheIsBuiltAgain) {
    SkyCache cache;
    const auto a = key({7});
    uses(cache, {a, a, a});
    cache.invalidate();  // new targets: the image is gone
    EXPECT_EQ(uses(cache, {a, a, a}), (std::vector<Use>{Use::Draw, Use::Build, Use::Reuse}));
}

}  // namespace
