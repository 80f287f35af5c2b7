// Read-back frames handed from the render loop to encoder threads through a bounded queue:
// push() copies a frame (or what Prepare makes of it) and returns at once while there is room,
// and waits while the queue is full, so memory stays bounded (queue + one frame per thread)
// whatever the frame count. With one thread, frames are encoded in push order; with several,
// in any order.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

#include "core/non_copyable.hpp"

namespace crystals {

struct QueuedFrame {
    uint32_t frame;
    std::vector<uint8_t> bytes;  // the pixels pushed, or what the queue's Prepare made of them
};

class EncoderQueue : NonMovable {
  public:
    using Encode = std::function<void(const QueuedFrame&)>;
    // What push() keeps of the pixels, made on the pushing thread into a buffer of the queue
    // (its bytes replaced, its capacity kept): by default a copy. A PNG sequence filters the
    // rows there instead, in the one pass that reads the read-back frame anyway.
    using Prepare = std::function<void(std::span<const uint8_t> rgba, std::vector<uint8_t>& into)>;
    enum class Priority { Normal, Background };
    // `capacity` frames waiting at most (>= 1); `encode` runs on `threads` threads (>= 1).
    // Background threads run below the render loop's priority (Linux): they take the time the
    // renderer leaves idle first, and the bounded queue still makes them keep up.
    EncoderQueue(unsigned threads, size_t capacity, Encode encode,
                 Priority priority = Priority::Normal, Prepare prepare = nullptr);
    // Discards the frames still waiting, lets the threads finish the one in hand, joins them.
    ~EncoderQueue();

    // Queues a copy of `rgba` (or what Prepare makes of it); waits while the queue is full.
    // Rethrows the first encoder error, or what Prepare throws.
    void push(uint32_t frame, std::span<const uint8_t> rgba);
    // Waits until every queued frame is encoded; rethrows the first encoder error.
    void drain();
    // Frames pushed and not yet encoded.
    size_t pending() const;

  private:
    void work(Priority priority);
    void rethrowFailure();  // with mutex_ held

    Encode encode_;
    Prepare prepare_;
    size_t capacity_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;  // workers: a frame or stop; push and drain: room or done
    std::deque<QueuedFrame> waiting_;
    std::vector<std::vector<uint8_t>> spare_;  // buffers of encoded frames, reused by push
    size_t inHand_ = 0;
    bool stop_ = false;
    std::exception_ptr failure_;
    std::vector<std::thread> threads_;
};

// Threads for PNG encoding: one per core, at most 8.
unsigned encoderThreads();
// The queue's capacity for frames of `frameBytes`: two per thread within 64 MiB, at least one.
size_t queueCapacity(size_t frameBytes, unsigned threads);

}  // namespace crystals
