#include "app/shared/event_playback.hpp"

namespace crystals {

void EventPlayback::pressThrough(uint32_t frame, SceneState& scene, double now) {
    for (; next_ < events_.size() && events_[next_].frame <= frame; ++next_)
        pressKey(scene, events_[next_].key, now);
}

void EventPlayback::pressBefore(uint32_t frame, SceneState& scene, double (*timeOf)(uint32_t)) {
    for (; next_ < events_.size() && events_[next_].frame < frame; ++next_)
        pressKey(scene, events_[next_].key, timeOf(events_[next_].frame));
}

}  // namespace crystals
