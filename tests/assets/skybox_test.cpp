// The generated sky cube map, decoded with stb_image as the engine does: six 1024 x 1024 RGB
// faces that join without seams under the OpenGL / Vulkan cube-map convention, and that look like
// a sky (blue above, a pale sea of clouds below, not uniform).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

namespace {

constexpr std::array<const char*, 6> kNames = {"right", "left", "top", "bottom", "front", "back"};
constexpr int kSize = 1024;

struct Face {
    std::vector<unsigned char> rgb;
    glm::dvec3 at(int col, int row) const {
        const unsigned char* p = &rgb[(static_cast<size_t>(row) * kSize + col) * 3];
        return glm::dvec3(p[0], p[1], p[2]) / 255.0;
    }
};

// The convention, written out again here from the specification rather than shared with the
// generator: the direction through (sc, tc) of a face, and back.
glm::dvec3 direction(int face, double sc, double tc) {
    switch (face) {
        case 0:
            return {1, -tc, -sc};
        case 1:
            return {-1, -tc, sc};
        case 2:
            return {sc, 1, tc};
        case 3:
            return {sc, -1, -tc};
        case 4:
            return {sc, -tc, 1};
        default:
            return {-sc, -tc, -1};
    }
}

struct Texel {
    int face, col, row;
};

Texel lookup(const glm::dvec3& d) {
    const glm::dvec3 a = glm::abs(d);
    int face;
    double sc, tc;
    if (a.x >= a.y && a.x >= a.z) {
        face = d.x > 0 ? 0 : 1;
        sc = (d.x > 0 ? -d.z : d.z) / a.x;
        tc = -d.y / a.x;
    } else if (a.y >= a.z) {
        face = d.y > 0 ? 2 : 3;
        sc = d.x / a.y;
        tc = (d.y > 0 ? d.z : -d.z) / a.y;
    } else {
        face = d.z > 0 ? 4 : 5;
        sc = (d.z > 0 ? d.x : -d.x) / a.z;
        tc = -d.y / a.z;
    }
    auto index = [](double c) {
        return std::clamp(static_cast<int>(std::floor((c + 1.0) / 2.0 * kSize)), 0, kSize - 1);
    };
    return {face, index(sc), index(tc)};
}

double coordinate(int i) {
    return 2.0 * (i + 0.5) / kSize - 1.0;
}

class Skybox : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        const auto start = std::chrono::steady_clock::now();
        for (size_t i = 0; i < kNames.size(); ++i) {
            const std::string path =
                std::string(CRYSTALS_ARCHIVE_DIR) + "/textures/skybox/" + kNames[i] + ".png";
            int w = 0, h = 0, channels = 0;
            unsigned char* pixels = stbi_load(path.c_str(), &w, &h, &channels, 3);
            ASSERT_NE(pixels, nullptr) << path << ": " << stbi_failure_reason();
            EXPECT_EQ(w, kSize) << path;
            EXPECT_EQ(h, kSize) << path;
            EXPECT_EQ(channels, 3) << path << " is not RGB";
            faces_[i].rgb.assign(pixels, pixels + static_cast<size_t>(w) * h * 3);
            stbi_image_free(pixels);
        }
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        std::printf("decoded the six faces with stb_image in %.0f ms\n", ms);
    }
    static std::array<Face, 6> faces_;
};
std::array<Face, 6> Skybox::faces_;

// For every border texel of every face, the texel just across the edge (found through its
// direction): the mean absolute difference per channel, over all borders, and the same with the
// neighbour's border read backwards (a wrong pairing, which the check must be able to tell).
struct Seams {
    double worst = 0.0;     // the worst of the 24 face sides
    double right = 0.0;     // mean over all of them
    double reversed = 0.0;  // mean over all, the neighbour's border read in the wrong order
};

Seams measureSeams(const std::array<Face, 6>& faces) {
    Seams s;
    const double beyond = 1.0 + 1.0 / kSize;  // half a texel past the edge, on the face's plane
    int sides = 0;
    for (int face = 0; face < 6; ++face) {
        for (int side = 0; side < 4; ++side) {
            double sum = 0.0, reversedSum = 0.0;
            for (int i = 0; i < kSize; ++i) {
                const int j = kSize - 1 - i;
                // side 0: row 0, 1: last row, 2: column 0, 3: last column.
                const int col = side == 2 ? 0 : side == 3 ? kSize - 1 : i;
                const int row = side == 0 ? 0 : side == 1 ? kSize - 1 : i;
                const double sc = side == 2 ? -beyond : side == 3 ? beyond : coordinate(col);
                const double tc = side == 0 ? -beyond : side == 1 ? beyond : coordinate(row);
                const Texel other = lookup(direction(face, sc, tc));
                EXPECT_NE(other.face, face);
                const bool onBorder = other.col == 0 || other.col == kSize - 1 || other.row == 0 ||
                                      other.row == kSize - 1;
                EXPECT_TRUE(onBorder);
                const glm::dvec3 here = faces[face].at(col, row);
                const glm::dvec3 there = faces[other.face].at(other.col, other.row);
                sum += glm::dot(glm::abs(here - there), glm::dvec3(1.0 / 3.0));
                // The same border of the other face, walked the other way.
                const Texel mirrored = lookup(
                    direction(face, side >= 2 ? sc : coordinate(j), side < 2 ? tc : coordinate(j)));
                const glm::dvec3 wrong = faces[mirrored.face].at(mirrored.col, mirrored.row);
                reversedSum += glm::dot(glm::abs(here - wrong), glm::dvec3(1.0 / 3.0));
            }
            s.worst = std::max(s.worst, sum / kSize);
            s.right += sum / kSize;
            s.reversed += reversedSum / kSize;
            ++sides;
        }
    }
    s.right /= sides;
    s.reversed /= sides;
    return s;
}

TEST_F(Skybox, FacesJoinWithoutSeams) {
    const Seams s = measureSeams(faces_);
    std::printf("seams: worst side %.3f/255, mean %.3f/255; wrong pairing %.3f/255\n",
                s.worst * 255, s.right * 255, s.reversed * 255);
    EXPECT_LT(s.worst, 2.0 / 255.0);
    // The check is not trivially met: the wrong pairing differs much more.
    EXPECT_GT(s.reversed, 4.0 * s.right);
    EXPECT_GT(s.reversed, 4.0 / 255.0);
}

TEST_F(Skybox, FacesAreNotUniform) {
    for (size_t i = 0; i < faces_.size(); ++i) {
        double sum = 0.0, squares = 0.0;
        const size_t n = faces_[i].rgb.size();
        for (const unsigned char v : faces_[i].rgb) {
            sum += v;
            squares += static_cast<double>(v) * v;
        }
        const double mean = sum / n;
        const double deviation = std::sqrt(squares / n - mean * mean);
        EXPECT_GT(deviation, 4.0) << kNames[i];
    }
}

TEST_F(Skybox, LooksLikeASky) {
    auto mean = [](const Face& f, int rowFrom, int rowTo) {
        glm::dvec3 sum(0.0);
        for (int row = rowFrom; row < rowTo; ++row) {
            for (int col = 0; col < kSize; ++col) sum += f.at(col, row);
        }
        return sum / static_cast<double>((rowTo - rowFrom) * kSize);
    };
    const glm::dvec3 top = mean(faces_[2], 0, kSize);
    const glm::dvec3 bottom = mean(faces_[3], 0, kSize);
    EXPECT_GT(top.b, top.r + 0.1) << "the sky above is blue";
    EXPECT_GT(bottom.r, 0.55) << "the sea of clouds below is mostly white";
    EXPECT_LT(bottom.b - bottom.r, top.b - top.r) << "the sea of clouds is paler than the sky";
    // On a side face, the row just above the horizon is paler than the zenith's blue.
    for (int face : {0, 1, 4, 5}) {
        const glm::dvec3 horizon = mean(faces_[face], kSize / 2 - 8, kSize / 2 - 4);
        EXPECT_GT(horizon.r, 0.5) << kNames[face];
    }
}

}  // namespace
