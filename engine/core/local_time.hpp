// The wall clock as people read it: local time, to the millisecond (log lines, file names).
#pragma once

#include <ctime>

namespace crystals {

struct LocalTime {
    std::tm fields;  // local calendar time, to the second
    int millis;      // 0..999
};

LocalTime localTimeNow();

}  // namespace crystals
