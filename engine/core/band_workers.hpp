// Work split into contiguous bands done side by side: threads kept for the object's life (a
// frame's work is too short to start threads for), the caller's own thread doing the first band.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "core/non_copyable.hpp"

namespace crystals {

class BandWorkers : NonMovable {
  public:
    // `bands` >= 1: bands - 1 threads.
    explicit BandWorkers(unsigned bands);
    ~BandWorkers();
    unsigned bands() const { return bands_; }

    // Calls work(begin, end) once for each of bands() contiguous parts of [0, count), in
    // parallel, and returns when all are done. `work` must not throw.
    void run(uint32_t count, const std::function<void(uint32_t, uint32_t)>& work);

  private:
    void serve(unsigned band);
    void doBand(unsigned band) const;

    const unsigned bands_;
    std::mutex mutex_;
    std::condition_variable started_, finished_;
    const std::function<void(uint32_t, uint32_t)>* work_ = nullptr;
    uint32_t count_ = 0;
    uint64_t generation_ = 0;  // one a run
    unsigned pending_ = 0;     // threads still in this run
    bool stopping_ = false;
    std::vector<std::thread> threads_;
};

}  // namespace crystals
