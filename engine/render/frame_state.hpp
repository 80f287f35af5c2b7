// Everything one frame's recording reads: time, camera matrices, the crystals' model matrices.
#pragma once

#include <array>
#include <cstdint>

#include <glm/glm.hpp>

namespace crystals {

struct OverlayFrame;

struct FrameState {
    double time = 0.0;  // seconds
    uint32_t frame = 0;
    glm::vec3 eye{0.0f};
    glm::mat4 view{1.0f}, skyView{1.0f}, projection{1.0f};
    std::array<glm::mat4, 3> models{glm::mat4(1.0f), glm::mat4(1.0f), glm::mat4(1.0f)};
    glm::vec2 mouse{0.0f};                  // pixels, GL window coordinates (origin bottom-left)
    glm::uvec2 resolution{1, 1};            // pixels of the target
    const OverlayFrame* overlay = nullptr;  // the overlay's draw lists; null: not shown
};

}  // namespace crystals
