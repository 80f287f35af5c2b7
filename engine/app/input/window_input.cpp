// The window's input: keys, the mouse (the camera's drag, the overlay's panel) and what the
// overlay's controls ask for.
#include "app/window/window_app.hpp"
#include "app/window/window_controls.hpp"
#include "scene/scene.hpp"

namespace crystals {

void WindowApp::onKey(int key, int action) {
    if (action == GLFW_REPEAT) return;
    input_.key(key, action == GLFW_PRESS);
    if (action != GLFW_PRESS) return;
    const KeyCommand command = commandForKey(key);
    switch (command.kind) {
        case KeyCommand::Kind::Animate:
            pressKey(scene_, command.animation, now_);
            break;
        case KeyCommand::Kind::ToggleEffect:
            toggleEffect(static_cast<size_t>(command.effect));
            break;
        case KeyCommand::Kind::Screenshot:
            screenshotWanted_ = true;
            break;
        case KeyCommand::Kind::ToggleFullscreen:
            window_.toggleFullscreen();
            break;
        case KeyCommand::Kind::ToggleOverlay:
            toggleOverlay();
            break;
        case KeyCommand::Kind::Quit:
            glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE);
            break;
        case KeyCommand::Kind::None:
            break;
    }
}

void WindowApp::onMouseButton(int button, int action) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    const bool pressed = action == GLFW_PRESS;
    leftHeld_ = pressed;
    leftPressed_ = leftPressed_ || pressed;
    // A press over the panel is the panel's: no camera drag starts.
    if (!pressed || !overlay_.covers(cursorInFrame())) input_.mouseButton(pressed);
}

void WindowApp::toggleOverlay() {
    overlay_.toggle();
    log_.info(overlay_.shown() ? "overlay shown" : "overlay hidden");
}

glm::vec2 WindowApp::cursorInFrame() const {
    const VkExtent2D extent = output_->extent();
    const VkExtent2D size = window_.windowSize();
    if (size.width == 0 || size.height == 0) return glm::vec2(-1.0f);
    const glm::dvec2 cursor = input_.cursorPosition();
    return glm::vec2(cursor.x * extent.width / size.width, cursor.y * extent.height / size.height);
}

OverlayInput WindowApp::overlayInput(float seconds) {
    const VkExtent2D extent = output_->extent();
    OverlayInput in;
    in.displaySize = {float(extent.width), float(extent.height)};
    in.contentScale = window_.contentScale();
    in.deltaSeconds = seconds;
    in.mouse = cursorInFrame();
    in.mouseDown = leftHeld_ || leftPressed_;
    leftPressed_ = false;
    return in;
}

void WindowApp::apply(const OverlayActions& actions) {
    if (actions.trigger && triggerCrystal(scene_, *actions.trigger, now_))
        log_.info(std::string(kCrystals[*actions.trigger].name) + " started from the overlay");
    if (actions.fovDegrees) fov_ = *actions.fovDegrees;
    if (const auto& m = actions.uniform)  // before any edit of the chain moves the effects
        renderer_->setEffectUniform(m->effect, m->uniform, m->component, m->value);
    if (actions.toggleEffect) toggleEffect(*actions.toggleEffect);
    if (actions.chainEdit && editChainAndLog(*renderer_, *actions.chainEdit, log_))
        title_.refresh(wallClock(), *renderer_);
    if (actions.samples) setSamplesAndLog(*renderer_, *actions.samples, log_);
    if (actions.toggleVsync) setVsyncAndLog(*output_, overlay_, !output_->vsync(), log_);
    if (actions.vsyncLockedClicked) log_.info(output_->vsyncLocked());
}

void WindowApp::onCursor(glm::dvec2 position) {
    const VkExtent2D size = window_.windowSize();
    const glm::vec2 turn = input_.cursor(position, {size.width, size.height});
    if (turn != glm::vec2(0.0f)) turnCamera(scene_.camera, turn.x, turn.y);
}

void WindowApp::toggleEffect(size_t i) {
    if (toggleEffectAndLog(*renderer_, i, log_)) title_.refresh(wallClock(), *renderer_);
}

FrameState WindowApp::frameState(uint32_t frame) const {
    const VkExtent2D extent = output_->extent();
    FrameState state = makeFrameState(scene_, now_, frame, extent.width, extent.height, fov_);
    const glm::dvec2 cursor = input_.cursorPosition();
    const VkExtent2D size = window_.windowSize();
    if (size.width > 0 && size.height > 0)  // GL window coordinates: pixels, origin bottom-left
        state.mouse = {cursor.x * extent.width / size.width,
                       extent.height - cursor.y * extent.height / size.height};
    return state;
}

}  // namespace crystals
