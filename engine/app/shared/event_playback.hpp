// --events played back: each key pressed once, before the first drawing of its frame.
#pragma once

#include <cstdint>
#include <span>

#include "app/shared/simulation.hpp"
#include "cli/options.hpp"

namespace crystals {

class EventPlayback {
  public:
    // `events` in frame order, as parseOptions leaves them; they must outlive the playback.
    explicit EventPlayback(std::span<const KeyEvent> events) : events_(events) {}

    // Presses the keys of every frame up to `frame` not pressed yet, at time `now`.
    void pressThrough(uint32_t frame, SceneState& scene, double now);
    // Presses the keys of every frame before `frame`, each at its own frame's `timeOf(frame)`:
    // the scene of a run started at `frame` is that of a run from 0 (--first-frame).
    void pressBefore(uint32_t frame, SceneState& scene, double (*timeOf)(uint32_t));

  private:
    std::span<const KeyEvent> events_;
    size_t next_ = 0;
};

}  // namespace crystals
