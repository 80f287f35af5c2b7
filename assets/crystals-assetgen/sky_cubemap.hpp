// The cloud-sky cube map: six square RGB faces computed from the 3-D direction of each texel,
// so that neighbouring faces agree along their shared edges.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/cube_faces.hpp"

namespace assetgen {

// Face order and file names: +X, -X, +Y, -Y, +Z, -Z.
inline constexpr std::array<const char*, 6> kSkyFaceNames = {"right",  "left",  "top",
                                                             "bottom", "front", "back"};
inline constexpr int kSkyFaceSize = 1024;

// The direction through face `face` at sc, tc in [-1, 1]: the engine's convention
// (scene/cube_faces.hpp), which the host's sky samples by.
using crystals::cubeDirection;

// The sky's colour along a direction (any length), each channel in [0, 1]. +Y is up.
glm::vec3 skyColour(const glm::vec3& direction);

// The six faces, `size` x `size` RGB each, rows top to bottom; `threads` workers share the rows
// (the result does not depend on how many).
std::array<std::vector<uint8_t>, 6> renderSkybox(int size, int threads);

// A face as PNG bytes (stb_image_write, at the generator's compression settings).
std::string encodePng(const std::vector<uint8_t>& rgb, int size);

}  // namespace assetgen
