#include "app/input/script_playback.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace crystals {

void ScriptPlayback::play(uint32_t tick) {
    for (; next_ < steps_.size() && steps_[next_].frame <= tick; ++next_) playStep(steps_[next_]);
}

void ScriptPlayback::playStep(const ScriptStep& step) {
    using Kind = ScriptStep::Kind;
    const int key = step.key.empty() ? GLFW_KEY_UNKNOWN : glfwKeyForName(step.key).value_or(0);
    switch (step.kind) {
        case Kind::Tap:
            handler_->onKey(key, GLFW_PRESS);
            handler_->onKey(key, GLFW_RELEASE);
            break;
        case Kind::Press:
            handler_->onKey(key, GLFW_PRESS);
            break;
        case Kind::Release:
            handler_->onKey(key, GLFW_RELEASE);
            break;
        case Kind::Size:
            glfwSetWindowSize(window_, step.x, step.y);
            break;
        case Kind::Drag: {
            const glm::dvec2 from = input_->cursorPosition();
            handler_->onMouseButton(GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS);
            handler_->onCursor(from + glm::dvec2(step.x, step.y));
            handler_->onMouseButton(GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE);
            break;
        }
        case Kind::Iconify:
            glfwIconifyWindow(window_);
            break;
        case Kind::Restore:
            glfwRestoreWindow(window_);
            break;
        case Kind::Close:
            glfwSetWindowShouldClose(window_, GLFW_TRUE);
            break;
    }
}

}  // namespace crystals
