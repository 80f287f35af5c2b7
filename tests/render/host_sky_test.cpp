// The host's sky (engine/render/host_sky) on cube maps made here: each direction sees its face,
// the faces' edges filtered across, the levels blended by the level of detail's fraction, and the
// vector code's bytes the portable code's. Its pictures against the device's are
// host_sky_frames_test's.
#include "render/host_sky.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

namespace crystals {
namespace {

using Rgba = std::array<uint8_t, 4>;

// Six faces of each level in one allocation, as a cube map image lies in memory.
struct TestCube {
    std::vector<std::vector<uint8_t>> storage;
    std::vector<CubeLevel> levels;

    // `texel(level, face, i, j)` gives each texel.
    template <class Texel>
    TestCube(uint32_t side, uint32_t levelCount, Texel texel) {
        for (uint32_t l = 0, s = side; l < levelCount; ++l, s = std::max(1u, s / 2)) {
            std::vector<uint8_t>& bytes = storage.emplace_back(size_t(s) * s * 4 * 6);
            CubeLevel level{s, size_t(s) * 4, {}};
            for (int f = 0; f < 6; ++f) {
                level.faces[f] = bytes.data() + size_t(f) * s * s * 4;
                for (uint32_t j = 0; j < s; ++j)
                    for (uint32_t i = 0; i < s; ++i) {
                        const Rgba c = texel(l, f, i, j);
                        std::memcpy(bytes.data() + ((size_t(f) * s + j) * s + i) * 4, c.data(), 4);
                    }
            }
            levels.push_back(level);
        }
    }
};

const std::array<Rgba, 6> kFaceColors = {Rgba{250, 10, 10, 255},  Rgba{10, 250, 10, 255},
                                         Rgba{10, 10, 250, 255},  Rgba{250, 250, 10, 255},
                                         Rgba{250, 10, 250, 255}, Rgba{10, 250, 250, 255}};

HostSkyView lookingAlong(glm::vec3 direction, float fovDegrees, uint32_t width, uint32_t height,
                         float lod = 0.0f) {
    const glm::vec3 up = std::abs(direction.y) > 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    const glm::mat4 view = glm::lookAt(glm::vec3(0.0f), direction, up);
    const glm::mat4 proj =
        glm::perspectiveRH_ZO(glm::radians(fovDegrees), float(width) / float(height), 0.1f, 100.0f);
    return {glm::inverse(proj * view), lod, width, height};
}

std::vector<uint8_t> draw(const TestCube& cube, const HostSkyView& view,
                          HostSkyCode code = HostSkyCode::Fastest) {
    std::vector<uint8_t> pixels(size_t(view.width) * view.height * 4);
    drawHostSkyRows(cube.levels, view, 0, view.height, pixels.data(), size_t(view.width) * 4, code);
    return pixels;
}

Rgba pixel(const std::vector<uint8_t>& pixels, uint32_t width, uint32_t x, uint32_t y) {
    Rgba c;
    std::memcpy(c.data(), pixels.data() + (size_t(y) * width + x) * 4, 4);
    return c;
}

TEST(HostSky, EachDirectionSeesItsFace) {
    const TestCube cube(8, 1, [](uint32_t, int f, uint32_t, uint32_t) { return kFaceColors[f]; });
    const std::array<glm::vec3, 6> axes = {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0),
                                           glm::vec3(0, 1, 0), glm::vec3(0, -1, 0),
                                           glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)};
    for (int f = 0; f < 6; ++f)
        for (HostSkyCode code : {HostSkyCode::Fastest, HostSkyCode::Portable}) {
            // 40 degrees: the whole view within the face, away from its edges.
            const std::vector<uint8_t> sky = draw(cube, lookingAlong(axes[f], 40.0f, 24, 16), code);
            for (uint32_t y = 0; y < 16; ++y)
                for (uint32_t x = 0; x < 24; ++x)
                    ASSERT_EQ(pixel(sky, 24, x, y), kFaceColors[f])
                        << "face " << f << ", pixel " << x << "," << y;
        }
}

// Seamless: a texel beyond a face's edge is the neighbouring face's, so across the edge of +X
// and +Z the colour goes from one face's to the other's through blends of the two, and nowhere
// jumps to a colour that neither face has.
TEST(HostSky, FacesEdgesAreFilteredAcross) {
    const TestCube cube(4, 1, [](uint32_t, int f, uint32_t, uint32_t) { return kFaceColors[f]; });
    for (HostSkyCode code : {HostSkyCode::Fastest, HostSkyCode::Portable}) {
        // The edge runs down the middle of the view, half a texel either side of it blended.
        const std::vector<uint8_t> sky = draw(cube, lookingAlong({1, 0, 1}, 30.0f, 64, 8), code);
        const Rgba x = kFaceColors[0], z = kFaceColors[4];
        int blended = 0;
        for (uint32_t col = 0; col < 64; ++col) {
            const Rgba c = pixel(sky, 64, col, 4);
            for (int k = 0; k < 4; ++k) {
                ASSERT_GE(c[k], std::min(x[k], z[k])) << "pixel " << col;
                ASSERT_LE(c[k], std::max(x[k], z[k])) << "pixel " << col;
            }
            if (c != x && c != z) ++blended;
        }
        // Each face is of one colour: filtered apart (clamped each to its edge), none would blend.
        EXPECT_GT(blended, 0) << "no blend across the edge: the faces were filtered apart";
        // Looking along +X+Z with +Y up, the view's right is toward +Z.
        EXPECT_EQ(pixel(sky, 64, 0, 4), x);
        EXPECT_EQ(pixel(sky, 64, 63, 4), z);
    }
}

TEST(HostSky, LevelsBlendByTheFraction) {
    const TestCube cube(16, 5, [](uint32_t l, int, uint32_t, uint32_t) {
        return l == 0 ? Rgba{200, 100, 0, 255} : l == 1 ? Rgba{0, 100, 200, 255} : Rgba{0, 0, 0, 0};
    });
    const std::vector<uint8_t> sky = draw(cube, lookingAlong({0, 0, -1}, 40.0f, 16, 8, 0.25f));
    // 0.75 of level 0, 0.25 of level 1 (64 of 256), rounded.
    EXPECT_EQ(pixel(sky, 16, 8, 4), (Rgba{150, 100, 50, 255}));
    // Beyond the last level: the last level alone.
    const std::vector<uint8_t> last = draw(cube, lookingAlong({0, 0, -1}, 40.0f, 16, 8, 9.0f));
    EXPECT_EQ(pixel(last, 16, 8, 4), (Rgba{0, 0, 0, 0}));
    // At or below 0: level 0 alone.
    const std::vector<uint8_t> first = draw(cube, lookingAlong({0, 0, -1}, 40.0f, 16, 8, -1.0f));
    EXPECT_EQ(pixel(first, 16, 8, 4), (Rgba{200, 100, 0, 255}));
}

// The vector code (taken on a CPU with AVX2) must give the portable code's bytes, every level of
// detail and view, the faces' edges included: what a frame looks like must not depend on the CPU
// that drew its sky beyond what the device's own code does.
TEST(HostSky, VectorCodeGivesThePortableBytes) {
#if defined(__x86_64__)
    if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "no AVX2: the portable code is the one";
#else
    GTEST_SKIP() << "no vector code on this architecture";
#endif
    const TestCube cube(64, 7, [](uint32_t l, int f, uint32_t i, uint32_t j) {
        const uint32_t h =
            (i * 73856093u) ^ (j * 19349663u) ^ (uint32_t(f) * 83492791u) ^ (l << 20);
        return Rgba{uint8_t(h), uint8_t(h >> 8), uint8_t(h >> 16), uint8_t(255 - l)};
    });
    const std::array<glm::vec3, 5> directions = {
        glm::vec3(0.3f, 0.2f, -1.0f), glm::vec3(0.7f, 0.7f, 0.1f), glm::vec3(-1.0f, -0.99f, 1.0f),
        glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(0.577f, -0.577f, 0.577f)};
    for (const glm::vec3& d : directions)
        for (float lod : {0.0f, 0.5f, 1.24f, 3.0f})
            for (float fov : {20.0f, 58.3f, 120.0f}) {
                const HostSkyView view = lookingAlong(d, fov, 203, 61, lod);
                EXPECT_TRUE(draw(cube, view, HostSkyCode::Fastest) ==
                            draw(cube, view, HostSkyCode::Portable))
                    << "direction " << d.x << "," << d.y << "," << d.z << ", lod " << lod
                    << ", fov " << fov;
            }
}

}  // namespace
}  // namespace crystals
