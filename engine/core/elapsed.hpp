// Milliseconds between two points of the steady clock, for the figures the programs log.
#pragma once

#include <chrono>

namespace crystals {

inline double msSince(std::chrono::steady_clock::time_point t0,
                      std::chrono::steady_clock::time_point t1 = std::chrono::steady_clock::now()) {
    return std::chrono::duration<double, std::milli>(t1 - t0).count();
}

}  // namespace crystals
