// The window's input as calls on one handler: GLFW's key, mouse-button and cursor callbacks,
// and the --script steps (app/input/script_playback.hpp), go through the same three functions.
#pragma once

#include <glm/glm.hpp>

struct GLFWwindow;

namespace crystals {

class InputHandler {
  public:
    virtual void onKey(int glfwKey, int action) = 0;  // GLFW_PRESS, GLFW_RELEASE or GLFW_REPEAT
    virtual void onMouseButton(int button, int action) = 0;
    virtual void onCursor(glm::dvec2 position) = 0;  // window units

  protected:
    ~InputHandler() = default;
};

// Sends `window`'s callbacks to `handler` (kept as the window's user pointer), which must
// outlive them.
void forwardInput(GLFWwindow* window, InputHandler& handler);

}  // namespace crystals
