// --script played back in the window: each step before the frame it names, through the same
// handlers as the GLFW callbacks (app/input/glfw_callbacks.hpp), or on the window itself.
#pragma once

#include <cstdint>
#include <span>

#include "app/input/glfw_callbacks.hpp"
#include "app/input/input.hpp"
#include "cli/script_language.hpp"

namespace crystals {

class ScriptPlayback {
  public:
    // `steps` in frame order, as parseOptions leaves them; all four must outlive the playback.
    // `input` gives where a drag starts: the cursor as the handler last saw it.
    ScriptPlayback(std::span<const ScriptStep> steps, GLFWwindow* window, InputHandler& handler,
                   const InputState& input)
        : steps_(steps), window_(window), handler_(&handler), input_(&input) {}

    // Plays the steps up to tick `tick` not played yet.
    void play(uint32_t tick);

  private:
    void playStep(const ScriptStep& step);

    std::span<const ScriptStep> steps_;
    GLFWwindow* window_;
    InputHandler* handler_;
    const InputState* input_;
    size_t next_ = 0;
};

}  // namespace crystals
