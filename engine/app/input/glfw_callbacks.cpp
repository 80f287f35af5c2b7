#include "app/input/glfw_callbacks.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace crystals {
namespace {

InputHandler& handlerOf(GLFWwindow* window) {
    return *static_cast<InputHandler*>(glfwGetWindowUserPointer(window));
}

}  // namespace

void forwardInput(GLFWwindow* window, InputHandler& handler) {
    glfwSetWindowUserPointer(window, &handler);
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
        handlerOf(w).onKey(key, action);
    });
    glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int) {
        handlerOf(w).onMouseButton(button, action);
    });
    glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
        handlerOf(w).onCursor({x, y});
    });
}

}  // namespace crystals
