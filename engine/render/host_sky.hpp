// The sky drawn by the host, on a CPU device. skybox.frag's one sample per pixel, textureLod of
// the cube map along the pixel's view ray at the frame's level of detail, is on llvmpipe a
// general filtered cube-map sample compiled for any shader: some 13 ns of a core a pixel, half of
// a turning frame. The same sample written for this one case (the ray's direction stepped along
// each row, the face chosen as Vulkan's table does, four texels fetched and filtered in 8-bit
// fixed point, two levels blended where the level of detail has a fraction, the faces' edges
// filtered across as a seamless cube map's are) costs a fraction of it (docs/performance.md).
// The picture differs from the device's by at most a level or two of a channel
// (tests/render HostSkyFrames), within the golden tolerance.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace crystals {

// Where the host reads one level of the six faces: RGBA8 texels, `side` by `side`.
struct CubeLevel {
    uint32_t side = 0;
    size_t rowPitch = 0;                    // bytes
    std::array<const uint8_t*, 6> faces{};  // by Vulkan's layer order: +X -X +Y -Y +Z -Z
};

struct HostSkyView {
    glm::mat4 clipToWorld{1.0f};  // inverse(projection * rotation-only view)
    float lod = 0.0f;             // skybox.frag's skyLod
    uint32_t width = 0, height = 0;
};

// The code that draws it: the fastest this CPU runs (256-bit vectors where it has AVX2), or the
// portable one, which gives the same bytes (render_unit_test HostSky).
enum class HostSkyCode { Fastest, Portable };

// Rows [rowBegin, rowEnd) of the sky, bottom-up as every image of the renderer (GL's order),
// into `out` (RGBA8, `outPitch` bytes a row).
void drawHostSkyRows(const std::vector<CubeLevel>& levels, const HostSkyView& view,
                     uint32_t rowBegin, uint32_t rowEnd, uint8_t* out, size_t outPitch,
                     HostSkyCode code = HostSkyCode::Fastest);

}  // namespace crystals
