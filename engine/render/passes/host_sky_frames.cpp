#include "render/passes/host_sky_frames.hpp"

#include <algorithm>
#include <cstring>
#include <thread>

namespace crystals {
namespace {

// Beyond four bands the crystals, not the sky, hold a frame back.
unsigned skyBands() {
    return std::clamp(std::thread::hardware_concurrency(), 1u, 4u);
}

}  // namespace

HostSkyFrames::HostSkyFrames() : workers_(skyBands()) {}

void HostSkyFrames::draw(SkyCache::Use use, const vk::Image& scene,
                         const std::vector<CubeLevel>& levels, const HostSkyView& view) {
    uint8_t* pixels = scene.mapped;
    const size_t pitch = size_t(view.width) * 4;
    const size_t bytes = pitch * view.height;
    if (use == SkyCache::Use::Reuse) {
        workers_.run(view.height, [&](uint32_t begin, uint32_t end) {
            std::memcpy(pixels + begin * pitch, cache_.data() + begin * pitch,
                        (end - begin) * pitch);
        });
        return;
    }
    workers_.run(view.height, [&](uint32_t begin, uint32_t end) {
        drawHostSkyRows(levels, view, begin, end, pixels + begin * pitch, pitch);
    });
    if (use == SkyCache::Use::Build) cache_.assign(pixels, pixels + bytes);
}

}  // namespace crystals
