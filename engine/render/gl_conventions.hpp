// The one place where OpenGL's conventions meet Vulkan's, so that the GL-dialect shaders run
// unmodified and the picture is the one the GL demo shows:
// - Y: nothing is flipped while rendering. NDC y = -1 lands on row 0 in both APIs, so every
//   image holds its rows bottom-up exactly as a GL framebuffer does; texture coordinates,
//   gl_FragCoord (origin at row 0 = the bottom) and post-processing reads all agree with GL.
//   Only the output stages flip: the PNG writer and the presentation blit.
// - Winding: with the same row order, GL's counter-clockwise front faces have Vulkan's
//   clockwise orientation.
// - Depth: GL clips z to [-1, 1], Vulkan to [0, 1]; the projection maps near to 0, far to 1.
#pragma once

#include <glm/gtc/matrix_transform.hpp>

#include "vk/loader.hpp"

namespace crystals::gl {

inline constexpr VkFrontFace kFrontFace = VK_FRONT_FACE_CLOCKWISE;
inline constexpr bool kImagesBottomUp = true;

inline glm::mat4 projection(float fovYRadians, float aspect, float near, float far) {
    return glm::perspectiveRH_ZO(fovYRadians, aspect, near, far);
}

// Viewport covering the whole target, with GL's row order (no negative height).
inline VkViewport viewport(VkExtent2D extent) {
    return {0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
}

// The post-processing passes' viewport: GL's window depth of a full-screen pass. GL maps NDC z
// in [-1, 1] to 0.5 * z + 0.5; with this depth range Vulkan maps NDC z in [0, 1] the same way,
// so an effect reading gl_FragCoord.z sees 0.5 for the z = 0 full-screen triangle, as in GL.
inline VkViewport postViewport(VkExtent2D extent) {
    return {0.0f, 0.0f, float(extent.width), float(extent.height), 0.5f, 1.0f};
}

}  // namespace crystals::gl
