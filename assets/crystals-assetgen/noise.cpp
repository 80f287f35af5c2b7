#include "noise.hpp"

#include <algorithm>
#include <cmath>

namespace assetgen {
namespace {

// A 32-bit hash of a lattice point: a linear mix of the coordinates (each multiplied by its own
// odd constant, computed once per axis by the caller) through murmur3's finaliser.
uint32_t finalise(uint32_t h) {
    h ^= h >> 16;
    h *= 0x85ebca6bu;
    h ^= h >> 13;
    h *= 0xc2b2ae35u;
    h ^= h >> 16;
    return h;
}

constexpr uint32_t kMixX = 0x8da6b343u, kMixY = 0xd8163841u, kMixZ = 0xcb1ab31fu;

// The 12 cube-edge directions of improved noise, padded to 16 with four of them repeated.
constexpr float kGradients[16][3] = {
    {1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}, {1, 0, 1}, {-1, 0, 1}, {1, 0, -1}, {-1, 0, -1},
    {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1}, {1, 1, 0}, {0, -1, 1}, {-1, 1, 0}, {0, -1, -1}};

float corner(uint32_t hx, uint32_t hy, uint32_t hz, float fx, float fy, float fz) {
    const float* g = kGradients[finalise(hx ^ hy ^ hz) >> 28];
    return g[0] * fx + g[1] * fy + g[2] * fz;
}

float fade(float t) {
    return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}

float lerp(float a, float b, float t) {
    return a + (b - a) * t;
}

}  // namespace

float gradientNoise(const glm::vec3& p, uint32_t seed) {
    const float flx = std::floor(p.x), fly = std::floor(p.y), flz = std::floor(p.z);
    // The seed goes into the X term; (x + 1) * k is x * k + k in modular arithmetic.
    const uint32_t mixedSeed = seed * 0x9e3779b9u;
    const uint32_t xk = static_cast<uint32_t>(static_cast<int32_t>(flx)) * kMixX;
    const uint32_t x0 = mixedSeed ^ xk, x1 = mixedSeed ^ (xk + kMixX);
    const uint32_t y0 = static_cast<uint32_t>(static_cast<int32_t>(fly)) * kMixY;
    const uint32_t z0 = static_cast<uint32_t>(static_cast<int32_t>(flz)) * kMixZ;
    const uint32_t y1 = y0 + kMixY;
    const uint32_t z1 = z0 + kMixZ;
    const float fx = p.x - flx, fy = p.y - fly, fz = p.z - flz;
    const float u = fade(fx), v = fade(fy), w = fade(fz);
    const float x00 = lerp(corner(x0, y0, z0, fx, fy, fz), corner(x1, y0, z0, fx - 1, fy, fz), u);
    const float x10 =
        lerp(corner(x0, y1, z0, fx, fy - 1, fz), corner(x1, y1, z0, fx - 1, fy - 1, fz), u);
    const float x01 =
        lerp(corner(x0, y0, z1, fx, fy, fz - 1), corner(x1, y0, z1, fx - 1, fy, fz - 1), u);
    const float x11 =
        lerp(corner(x0, y1, z1, fx, fy - 1, fz - 1), corner(x1, y1, z1, fx - 1, fy - 1, fz - 1), u);
    return lerp(lerp(x00, x10, v), lerp(x01, x11, v), w);
}

float fbm(glm::vec3 p, int octaves, float maxFrequency, uint32_t seed) {
    float sum = 0.0f;
    float amplitude = 0.5f;
    float frequency = 1.0f;
    for (int i = 0; i < octaves; ++i) {
        // Full weight up to half the limit, none past it.
        const float weight = std::clamp(2.0f - 2.0f * frequency / maxFrequency, 0.0f, 1.0f);
        if (weight <= 0.0f) break;
        sum += amplitude * weight * gradientNoise(p, seed + static_cast<uint32_t>(i));
        // A rotation (an orthonormal matrix of short decimals) times two, then a shift.
        p = glm::vec3(0.00f * p.x + 1.60f * p.y + 1.20f * p.z + 5.3f,
                      -1.60f * p.x + 0.72f * p.y - 0.96f * p.z + 1.7f,
                      -1.20f * p.x - 0.96f * p.y + 1.28f * p.z + 9.1f);
        amplitude *= 0.5f;
        frequency *= 2.0f;
    }
    return sum;
}

}  // namespace assetgen
