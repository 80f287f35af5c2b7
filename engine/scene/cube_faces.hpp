// The cube-map face convention of OpenGL and Vulkan (Vulkan's "Cube Map Face Selection" table),
// in one place for the sky's generator (assets/crystals-assetgen) and the host's sky
// (render/host_sky): faces by layer +X -X +Y -Y +Z -Z; texel (col, row) of an N x N face at
// sc = 2 (col + 0.5) / N - 1, tc = 2 (row + 0.5) / N - 1, row 0 the first row of the image.
#pragma once

#include <glm/glm.hpp>

namespace crystals {

// The direction (not normalised, its major axis 1) through (sc, tc) of face `face`.
inline glm::vec3 cubeDirection(int face, float sc, float tc) {
    switch (face) {
        case 0:
            return {1.0f, -tc, -sc};
        case 1:
            return {-1.0f, -tc, sc};
        case 2:
            return {sc, 1.0f, tc};
        case 3:
            return {sc, -1.0f, -tc};
        case 4:
            return {sc, -tc, 1.0f};
        default:
            return {-sc, -tc, -1.0f};
    }
}

}  // namespace crystals
