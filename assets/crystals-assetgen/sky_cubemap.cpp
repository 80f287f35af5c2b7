// The sky: a blue gradient, deep at the zenith and pale at the horizon, over a sea of clouds;
// a sun with a soft glow in the direction of the scene's light, (2, 3, 1); fBm clouds on a
// curved layer above the viewer, seen in perspective (smaller and flatter toward the horizon),
// grey in their thick parts and lit on the sun's side. All of it depends only on the direction.
#include "sky_cubemap.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <thread>

#include <glm/geometric.hpp>

#include "noise.hpp"

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

namespace assetgen {
namespace {

float smoothstep(float edge0, float edge1, float x) {
    const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

glm::vec3 mix(const glm::vec3& a, const glm::vec3& b, float t) {
    return a + (b - a) * t;
}

// x to the power 2^k, by squaring.
float powTwo(float x, int k) {
    for (int i = 0; i < k; ++i) x *= x;
    return x;
}

const glm::vec3 kZenith(0.11f, 0.29f, 0.66f);
const glm::vec3 kSkyHorizon(0.68f, 0.80f, 0.93f);
const glm::vec3 kHaze(0.76f, 0.80f, 0.84f);
const glm::vec3 kDepthsBelow(0.30f, 0.42f, 0.60f);
const glm::vec3 kSunColour(1.0f, 0.92f, 0.76f);
const glm::vec3 kCloudLit(1.0f, 0.99f, 0.97f);
const glm::vec3 kCloudShade(0.55f, 0.59f, 0.67f);

// PNG settings, set once before any encoding (the variables are private to this file): the Sub
// filter on every row gives the smallest files here and decodes faster than the adaptive choice
// (which picks Paeth often, the slowest filter to undo).
const bool kPngConfigured = [] {
    stbi_write_png_compression_level = 8;
    stbi_write_force_png_filter = 1;
    return true;
}();

constexpr uint32_t kCloudSeed = 0x5eed0001u;
constexpr uint32_t kGroundSeed = 0x5eed0002u;
constexpr float kTexelAngle = 2.0f / kSkyFaceSize;  // about, at a face's centre

}  // namespace

glm::vec3 skyColour(const glm::vec3& direction) {
    const glm::vec3 d = glm::normalize(direction);
    const float y = d.y;
    const glm::vec3 sun = glm::normalize(glm::vec3(2.0f, 3.0f, 1.0f));
    const float toSun = std::max(glm::dot(d, sun), 0.0f);

    glm::vec3 colour;
    if (y >= 0.0f) {
        const float t = 1.0f - (1.0f - y) * (1.0f - y) * (1.0f - y);
        colour = mix(kSkyHorizon, kZenith, t);
    } else {
        // A sea of clouds far below (the scene floats in the sky, as in the original), lit from
        // above, with blue depths showing through its gaps.
        const float depth = -y + 0.08f;
        constexpr float scale = 2.0f;
        const glm::vec3 q = d * (scale / depth) + glm::vec3(31.7f, 0.0f, 11.3f);
        const float limit = 0.45f * depth * depth / (scale * kTexelAngle);
        const float n = fbm(q, 7, limit, kGroundSeed);
        colour = mix(kHaze, kDepthsBelow, smoothstep(0.0f, 0.5f, -y));
        const float coverage = smoothstep(-0.30f, 0.05f, n);
        if (coverage > 0.0f) {
            const float toward = fbm(q + sun * 0.10f, 5, limit, kGroundSeed);
            const float lit = std::clamp(0.60f + 2.5f * (n - toward), 0.0f, 1.0f);
            colour = mix(colour, mix(kCloudShade, kCloudLit, lit), coverage);
        }
    }
    // A haze band along the horizon, on both sides.
    colour = mix(colour, kHaze, 1.0f - smoothstep(0.0f, 0.05f, std::abs(y + 0.005f)));

    // The sun's glow on the sky, before the clouds (they hide it), then its disk.
    const float glow = 0.10f * powTwo(toSun, 3) + 0.35f * powTwo(toSun, 7);
    colour += kSunColour * glow;
    colour = mix(colour, glm::vec3(1.0f, 0.98f, 0.92f), smoothstep(0.99955f, 0.99975f, toSun));

    if (y > 0.0f) {
        // The cloud layer: a direction meets it at d / (y + h), flatter and denser toward the
        // horizon. The derivative of that point along y grows as 1 / (y + h)^2, which sets the
        // finest octave a texel can show.
        constexpr float h = 0.22f;
        constexpr float scale = 1.3f;
        const float reach = y + h;
        const glm::vec3 q = d * (scale / reach) + glm::vec3(17.3f, 5.1f, -9.7f);
        const float limit = 0.45f * reach * reach / (scale * kTexelAngle);
        const float n = fbm(q, 8, limit, kCloudSeed);
        // Large, soft-edged clouds with blue gaps; the low octaves decide where they are.
        const float coverage = smoothstep(-0.04f, 0.20f, n) * smoothstep(0.0f, 0.10f, y);
        if (coverage > 0.0f) {
            // Light: where the density drops toward the sun the cloud is lit, where it grows
            // the cloud is in its own shadow; thick parts are greyer.
            const float toward = fbm(q + sun * 0.10f, 5, limit, kCloudSeed);
            const float lit = std::clamp(0.55f + 3.0f * (n - toward), 0.0f, 1.0f);
            const float thickness = smoothstep(0.15f, 0.6f, n);
            glm::vec3 cloud = mix(kCloudShade, kCloudLit, lit * (1.0f - 0.45f * thickness));
            cloud += kSunColour * (0.5f * powTwo(toSun, 5) * lit);
            colour = mix(colour, cloud, coverage);
        }
    }
    return glm::clamp(colour, glm::vec3(0.0f), glm::vec3(1.0f));
}

std::array<std::vector<uint8_t>, 6> renderSkybox(int size, int threads) {
    std::array<std::vector<uint8_t>, 6> faces;
    for (auto& face : faces) face.resize(static_cast<size_t>(size) * size * 3);
    std::atomic<int> nextRow{0};
    const int rows = 6 * size;
    auto work = [&] {
        for (int job = nextRow++; job < rows; job = nextRow++) {
            const int face = job / size;
            const int row = job % size;
            uint8_t* out = faces[face].data() + static_cast<size_t>(row) * size * 3;
            const float tc = 2.0f * (static_cast<float>(row) + 0.5f) / size - 1.0f;
            for (int col = 0; col < size; ++col) {
                const float sc = 2.0f * (static_cast<float>(col) + 0.5f) / size - 1.0f;
                const glm::vec3 c = skyColour(cubeDirection(face, sc, tc));
                for (int k = 0; k < 3; ++k) {
                    *out++ = static_cast<uint8_t>(c[k] * 255.0f + 0.5f);
                }
            }
        }
    };
    std::vector<std::thread> workers;
    for (int i = 1; i < threads; ++i) workers.emplace_back(work);
    work();
    for (std::thread& t : workers) t.join();
    return faces;
}

std::string encodePng(const std::vector<uint8_t>& rgb, int size) {
    static_cast<void>(kPngConfigured);
    std::string png;
    auto append = [](void* context, void* data, int bytes) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                                   static_cast<size_t>(bytes));
    };
    if (stbi_write_png_to_func(append, &png, size, size, 3, rgb.data(), size * 3) == 0) {
        throw std::runtime_error("PNG encoding failed");
    }
    return png;
}

}  // namespace assetgen
