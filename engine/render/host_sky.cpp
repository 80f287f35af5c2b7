#include "render/host_sky.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "scene/cube_faces.hpp"

namespace crystals {
namespace {

// 8-bit fixed point: a blend weight is 0..256, the share of the second texel.
constexpr uint32_t kWeightOne = 256;
constexpr uint32_t kPairMask = 0x00FF00FFu;  // R and B; G and A after a shift by 8
constexpr uint32_t kPairRound = 0x00800080u;

uint32_t blend(uint32_t a, uint32_t b, uint32_t w) {
    const uint32_t rb =
        (((a & kPairMask) * (kWeightOne - w) + (b & kPairMask) * w + kPairRound) >> 8) & kPairMask;
    const uint32_t ga =
        ((((a >> 8) & kPairMask) * (kWeightOne - w) + ((b >> 8) & kPairMask) * w + kPairRound) >>
         8) &
        kPairMask;
    return rb | (ga << 8);
}

uint32_t weight(float fraction) {
    return static_cast<uint32_t>(fraction * float(kWeightOne) + 0.5f);
}

// A direction's face and its coordinates across it, by Vulkan's cube map face selection table.
struct FacePoint {
    int face;
    float sc, tc, ma;  // sc / ma and tc / ma span -1..1 across the face
};

FacePoint selectFace(float x, float y, float z) {
    const float ax = std::fabs(x), ay = std::fabs(y), az = std::fabs(z);
    if (ax >= ay && ax >= az) return x >= 0 ? FacePoint{0, -z, -y, ax} : FacePoint{1, z, -y, ax};
    if (ay >= az) return y >= 0 ? FacePoint{2, x, z, ay} : FacePoint{3, x, -z, ay};
    return z >= 0 ? FacePoint{4, x, -y, az} : FacePoint{5, -x, -y, az};
}

uint32_t load(const CubeLevel& level, int face, int i, int j) {
    uint32_t texel;
    std::memcpy(&texel, level.faces[face] + size_t(j) * level.rowPitch + size_t(i) * 4, 4);
    return texel;
}

// Texel (i, j) of `face`, where i or j may lie one beyond the face: a seamless cube map takes
// it from the face across that edge (at a corner, from one of the two).
uint32_t seamlessTexel(const CubeLevel& level, int face, int i, int j) {
    const int side = int(level.side);
    if (i >= 0 && i < side && j >= 0 && j < side) return load(level, face, i, j);
    const float scale = 2.0f / float(side);
    const glm::vec3 d =
        cubeDirection(face, (float(i) + 0.5f) * scale - 1.0f, (float(j) + 0.5f) * scale - 1.0f);
    const FacePoint p = selectFace(d.x, d.y, d.z);
    const float half = 0.5f * float(side) / p.ma;
    const int i2 = std::clamp(int(std::floor(p.sc * half + 0.5f * float(side))), 0, side - 1);
    const int j2 = std::clamp(int(std::floor(p.tc * half + 0.5f * float(side))), 0, side - 1);
    return load(level, p.face, i2, j2);
}

// Texel coordinates at a level: u = s * side - 0.5 with s = 0.5 * sc / ma + 0.5, written as
// the vector path computes them, operation for operation.
struct LevelPoint {
    int i, j;
    uint32_t wu, wv;
};

LevelPoint levelPoint(const FacePoint& p, uint32_t side) {
    const float half = 0.5f * float(side) / p.ma;
    const float centre = 0.5f * float(side) - 0.5f;
    const float u = p.sc * half + centre, v = p.tc * half + centre;
    const float fu = std::floor(u), fv = std::floor(v);
    return {int(fu), int(fv), weight(u - fu), weight(v - fv)};
}

uint32_t bilinear(const CubeLevel& level, const FacePoint& p) {
    const LevelPoint q = levelPoint(p, level.side);
    const uint32_t top = blend(seamlessTexel(level, p.face, q.i, q.j),
                               seamlessTexel(level, p.face, q.i + 1, q.j), q.wu);
    const uint32_t bottom = blend(seamlessTexel(level, p.face, q.i, q.j + 1),
                                  seamlessTexel(level, p.face, q.i + 1, q.j + 1), q.wu);
    return blend(top, bottom, q.wv);
}

// The levels a level of detail reads, and the second one's weight (Vulkan: a linear filter
// between floor(lod) and the next, magnification at 0 and below).
struct LevelPair {
    size_t first, second;
    uint32_t w;
};

LevelPair levelPair(float lod, size_t count) {
    if (!(lod > 0.0f)) return {0, 0, 0};
    const float last = float(count - 1);
    if (lod >= last) return {count - 1, count - 1, 0};
    const float base = std::floor(lod);
    const auto first = static_cast<size_t>(base);
    return {first, first + 1, weight(lod - base)};
}

// One row's view rays: direction(c) = base + c * step, the pixel centres' on the far plane.
struct RowRays {
    glm::vec3 base, step;
};

RowRays rowRays(const HostSkyView& view, uint32_t row) {
    const glm::mat4& m = view.clipToWorld;
    const float ndcY = (2.0f * float(row) + 1.0f) / float(view.height) - 1.0f;
    const float ndcX0 = 1.0f / float(view.width) - 1.0f;
    const glm::vec4 base = m[0] * ndcX0 + m[1] * ndcY + m[2] + m[3];
    const glm::vec4 step = m[0] * (2.0f / float(view.width));
    // A point on the far plane is xyz / w; w keeps its sign across a frustum's far plane.
    const float sign = base.w < 0.0f ? -1.0f : 1.0f;
    return {glm::vec3(base) * sign, glm::vec3(step) * sign};
}

uint32_t skyPixel(const std::vector<CubeLevel>& levels, const LevelPair& pair, const RowRays& r,
                  uint32_t column) {
    const float c = float(column);
    const FacePoint p =
        selectFace(r.base.x + c * r.step.x, r.base.y + c * r.step.y, r.base.z + c * r.step.z);
    const uint32_t first = bilinear(levels[pair.first], p);
    if (pair.w == 0) return first;
    return blend(first, bilinear(levels[pair.second], p), pair.w);
}

#if defined(__x86_64__)

// Eight pixels at a time: the same arithmetic in 256-bit vectors, the texels loaded by their
// byte offsets from the lowest face. A group with a texel beyond a face's edge is done by
// skyPixel: the seamless edge is rare and branchy.
struct VectorFaces {
    const uint8_t* base;
    __m256i offsets;  // by face
    __m256 half, centre;
    __m256i lastTexel;  // side - 2: the largest i and j whose neighbour is on the face
    __m256i pitch;
};

__attribute__((target("avx2"))) VectorFaces vectorFaces(const CubeLevel& level,
                                                        const uint8_t* base) {
    alignas(32) int32_t offsets[8] = {};
    for (int f = 0; f < 6; ++f) offsets[f] = int32_t(level.faces[f] - base);
    return {base,
            _mm256_load_si256(reinterpret_cast<const __m256i*>(offsets)),
            _mm256_set1_ps(0.5f * float(level.side)),
            _mm256_set1_ps(0.5f * float(level.side) - 0.5f),
            _mm256_set1_epi32(int(level.side) - 2),
            _mm256_set1_epi32(int(level.rowPitch))};
}

__attribute__((target("avx2"))) inline __m256i blend8(__m256i a, __m256i b, __m256i w) {
    // w in both 16-bit halves of each lane: each product fits its half, as in blend().
    const __m256i w2 = _mm256_or_si256(w, _mm256_slli_epi32(w, 16));
    const __m256i one = _mm256_set1_epi16(int16_t(kWeightOne));
    const __m256i wa = _mm256_sub_epi16(one, w2);
    const __m256i mask = _mm256_set1_epi32(int32_t(kPairMask));
    const __m256i round = _mm256_set1_epi16(0x80);
    const __m256i rb = _mm256_srli_epi16(
        _mm256_add_epi16(_mm256_add_epi16(_mm256_mullo_epi16(_mm256_and_si256(a, mask), wa),
                                          _mm256_mullo_epi16(_mm256_and_si256(b, mask), w2)),
                         round),
        8);
    const __m256i ga = _mm256_srli_epi16(
        _mm256_add_epi16(_mm256_add_epi16(_mm256_mullo_epi16(_mm256_srli_epi16(a, 8), wa),
                                          _mm256_mullo_epi16(_mm256_srli_epi16(b, 8), w2)),
                         round),
        8);
    return _mm256_or_si256(rb, _mm256_slli_epi16(ga, 8));
}

// Texels `at` and their right neighbours, eight lanes of byte offsets: a texel and the next lie
// side by side, so one 64-bit load brings both (eight loads beat AVX2's gathers on this EPYC).
__attribute__((target("avx2"))) inline __m256i loadPairs(const uint8_t* base, const int32_t* at) {
    long long q[4];
    for (int k = 0; k < 4; ++k) std::memcpy(&q[k], base + at[k], 8);
    return _mm256_setr_epi64x(q[0], q[1], q[2], q[3]);
}

__attribute__((target("avx2"))) inline void pairs8(const uint8_t* base, __m256i at, __m256i& left,
                                                   __m256i& right) {
    alignas(32) int32_t offsets[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(offsets), at);
    const __m256 a = _mm256_castsi256_ps(loadPairs(base, offsets));      // lanes 0-3
    const __m256 b = _mm256_castsi256_ps(loadPairs(base, offsets + 4));  // lanes 4-7
    // Low halves are the texels, high halves their neighbours; shuffle_ps interleaves the
    // 128-bit lanes (0 1 4 5 | 2 3 6 7), which permute4x64 puts back in order.
    left = _mm256_permute4x64_epi64(
        _mm256_castps_si256(_mm256_shuffle_ps(a, b, _MM_SHUFFLE(2, 0, 2, 0))),
        _MM_SHUFFLE(3, 1, 2, 0));
    right = _mm256_permute4x64_epi64(
        _mm256_castps_si256(_mm256_shuffle_ps(a, b, _MM_SHUFFLE(3, 1, 3, 1))),
        _MM_SHUFFLE(3, 1, 2, 0));
}

// The filtered texels of eight pixels at one level; false when one lane needs a texel beyond
// its face.
__attribute__((target("avx2"))) inline bool bilinear8(const VectorFaces& v, __m256i face, __m256 sc,
                                                      __m256 tc, __m256 ma, __m256i& out) {
    const __m256 half = _mm256_div_ps(v.half, ma);
    const __m256 u = _mm256_add_ps(_mm256_mul_ps(sc, half), v.centre);
    const __m256 t = _mm256_add_ps(_mm256_mul_ps(tc, half), v.centre);
    const __m256 fu = _mm256_floor_ps(u), fv = _mm256_floor_ps(t);
    const __m256i i = _mm256_cvttps_epi32(fu), j = _mm256_cvttps_epi32(fv);
    const __m256i zero = _mm256_setzero_si256();
    const __m256i outside = _mm256_or_si256(
        _mm256_or_si256(_mm256_cmpgt_epi32(zero, i), _mm256_cmpgt_epi32(zero, j)),
        _mm256_or_si256(_mm256_cmpgt_epi32(i, v.lastTexel), _mm256_cmpgt_epi32(j, v.lastTexel)));
    if (!_mm256_testz_si256(outside, outside)) return false;
    const __m256 scale = _mm256_set1_ps(float(kWeightOne));
    const __m256 halfWeight = _mm256_set1_ps(0.5f);
    const __m256i wu =
        _mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(_mm256_sub_ps(u, fu), scale), halfWeight));
    const __m256i wv =
        _mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(_mm256_sub_ps(t, fv), scale), halfWeight));
    const __m256i at =
        _mm256_add_epi32(_mm256_permutevar8x32_epi32(v.offsets, face),
                         _mm256_add_epi32(_mm256_mullo_epi32(j, v.pitch), _mm256_slli_epi32(i, 2)));
    const __m256i below = _mm256_add_epi32(at, v.pitch);
    __m256i p00, p10, p01, p11;
    pairs8(v.base, at, p00, p10);
    pairs8(v.base, below, p01, p11);
    out = blend8(blend8(p00, p10, wu), blend8(p01, p11, wu), wv);
    return true;
}

__attribute__((target("avx2"))) inline __m256 select(__m256 mask, __m256 yes, __m256 no) {
    return _mm256_blendv_ps(no, yes, mask);
}

// The faces of one level within 2 GiB above their lowest: the loads' offsets are 32-bit.
bool offsetsFit(const CubeLevel& level) {
    const uint8_t* lo = *std::min_element(level.faces.begin(), level.faces.end());
    const uint8_t* hi = *std::max_element(level.faces.begin(), level.faces.end());
    return size_t(hi - lo) + size_t(level.side) * level.rowPitch < size_t(INT32_MAX);
}

__attribute__((target("avx2"))) void drawRowsAvx2(const std::vector<CubeLevel>& levels,
                                                  const LevelPair& pair, const HostSkyView& view,
                                                  uint32_t rowBegin, uint32_t rowEnd, uint8_t* out,
                                                  size_t outPitch) {
    const CubeLevel& l0 = levels[pair.first];
    const CubeLevel& l1 = levels[pair.second];
    const VectorFaces v0 = vectorFaces(l0, *std::min_element(l0.faces.begin(), l0.faces.end()));
    const VectorFaces v1 = vectorFaces(l1, *std::min_element(l1.faces.begin(), l1.faces.end()));
    const __m256i w = _mm256_set1_epi32(int(pair.w));
    const __m256 lanes = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7);
    const __m256 zero = _mm256_setzero_ps();
    const __m256 signBit = _mm256_set1_ps(-0.0f);
    for (uint32_t row = rowBegin; row < rowEnd; ++row) {
        const RowRays r = rowRays(view, row);
        auto* pixels = reinterpret_cast<uint32_t*>(out + size_t(row - rowBegin) * outPitch);
        uint32_t c = 0;
        for (; c + 8 <= view.width; c += 8) {
            const __m256 col = _mm256_add_ps(_mm256_set1_ps(float(c)), lanes);
            const __m256 x = _mm256_add_ps(_mm256_set1_ps(r.base.x),
                                           _mm256_mul_ps(col, _mm256_set1_ps(r.step.x)));
            const __m256 y = _mm256_add_ps(_mm256_set1_ps(r.base.y),
                                           _mm256_mul_ps(col, _mm256_set1_ps(r.step.y)));
            const __m256 z = _mm256_add_ps(_mm256_set1_ps(r.base.z),
                                           _mm256_mul_ps(col, _mm256_set1_ps(r.step.z)));
            const __m256 ax = _mm256_andnot_ps(signBit, x), ay = _mm256_andnot_ps(signBit, y),
                         az = _mm256_andnot_ps(signBit, z);
            const __m256 isX =
                _mm256_and_ps(_mm256_cmp_ps(ax, ay, _CMP_GE_OQ), _mm256_cmp_ps(ax, az, _CMP_GE_OQ));
            const __m256 isY = _mm256_andnot_ps(isX, _mm256_cmp_ps(ay, az, _CMP_GE_OQ));
            const __m256 xPos = _mm256_cmp_ps(x, zero, _CMP_GE_OQ);
            const __m256 yPos = _mm256_cmp_ps(y, zero, _CMP_GE_OQ);
            const __m256 zPos = _mm256_cmp_ps(z, zero, _CMP_GE_OQ);
            const __m256 nx = _mm256_xor_ps(x, signBit), ny = _mm256_xor_ps(y, signBit),
                         nz = _mm256_xor_ps(z, signBit);
            const __m256 ma = select(isX, ax, select(isY, ay, az));
            const __m256 sc = select(isX, select(xPos, nz, z), select(isY, x, select(zPos, x, nx)));
            const __m256 tc = select(isX, ny, select(isY, select(yPos, z, nz), ny));
            // Face: 0/1 on X, 2/3 on Y, 4/5 on Z, the odd one negative.
            const __m256 axisBase =
                select(isX, zero, select(isY, _mm256_set1_ps(2.0f), _mm256_set1_ps(4.0f)));
            const __m256 positive = select(isX, xPos, select(isY, yPos, zPos));
            const __m256i face = _mm256_cvttps_epi32(
                _mm256_add_ps(axisBase, _mm256_andnot_ps(positive, _mm256_set1_ps(1.0f))));
            __m256i first, second = _mm256_setzero_si256();
            bool inside = bilinear8(v0, face, sc, tc, ma, first);
            if (inside && pair.w != 0) {
                inside = bilinear8(v1, face, sc, tc, ma, second);
                first = blend8(first, second, w);
            }
            if (inside) {
                _mm256_storeu_si256(reinterpret_cast<__m256i*>(pixels + c), first);
                continue;
            }
            for (uint32_t k = c; k < c + 8; ++k) pixels[k] = skyPixel(levels, pair, r, k);
        }
        for (; c < view.width; ++c) pixels[c] = skyPixel(levels, pair, r, c);
    }
}

bool useAvx2(const std::vector<CubeLevel>& levels, const LevelPair& pair) {
    return __builtin_cpu_supports("avx2") && offsetsFit(levels[pair.first]) &&
           offsetsFit(levels[pair.second]);
}

#endif

}  // namespace

void drawHostSkyRows(const std::vector<CubeLevel>& levels, const HostSkyView& view,
                     uint32_t rowBegin, uint32_t rowEnd, uint8_t* out, size_t outPitch,
                     HostSkyCode code) {
    const LevelPair pair = levelPair(view.lod, levels.size());
#if defined(__x86_64__)
    if (code == HostSkyCode::Fastest && useAvx2(levels, pair))
        return drawRowsAvx2(levels, pair, view, rowBegin, rowEnd, out, outPitch);
#endif
    for (uint32_t row = rowBegin; row < rowEnd; ++row) {
        const RowRays r = rowRays(view, row);
        auto* pixels = reinterpret_cast<uint32_t*>(out + size_t(row - rowBegin) * outPitch);
        for (uint32_t c = 0; c < view.width; ++c) pixels[c] = skyPixel(levels, pair, r, c);
    }
}

}  // namespace crystals
