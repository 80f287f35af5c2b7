#include "core/local_time.hpp"

#include <chrono>

namespace crystals {

LocalTime localTimeNow() {
    using namespace std::chrono;
    const auto now = system_clock::now();
    const std::time_t seconds = system_clock::to_time_t(now);
    LocalTime t{};
    t.millis = static_cast<int>(duration_cast<milliseconds>(now.time_since_epoch()).count() % 1000);
    localtime_r(&seconds, &t.fields);
    return t;
}

}  // namespace crystals
