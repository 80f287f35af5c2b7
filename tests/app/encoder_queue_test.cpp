// The bounded queue between the render loop and the encoder threads: order with one thread,
// every frame encoded with several, push waiting while the queue is full, and the first
// encoder error rethrown by push and drain, after which nothing more is encoded.
#include "app/headless/encoder_queue.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace crystals {
namespace {

const std::vector<uint8_t> kPixels = {1, 2, 3, 4};

TEST(EncoderQueue, OneThreadEncodesInPushOrder) {
    std::vector<uint32_t> order;
    EncoderQueue queue(1, 2, [&](const QueuedFrame& f) {
        EXPECT_EQ(f.bytes, kPixels);
        order.push_back(f.frame);
    });
    for (uint32_t k = 10; k < 40; ++k) queue.push(k, kPixels);
    queue.drain();
    std::vector<uint32_t> expected;
    for (uint32_t k = 10; k < 40; ++k) expected.push_back(k);
    EXPECT_EQ(order, expected);
    EXPECT_EQ(queue.pending(), 0u);
}

TEST(EncoderQueue, SeveralThreadsEncodeEveryFrameOnce) {
    std::mutex mutex;
    std::multiset<uint32_t> seen;
    EncoderQueue queue(4, 3, [&](const QueuedFrame& f) {
        std::lock_guard lock(mutex);
        seen.insert(f.frame);
    });
    for (uint32_t k = 0; k < 200; ++k) queue.push(k, kPixels);
    queue.drain();
    ASSERT_EQ(seen.size(), 200u);
    for (uint32_t k = 0; k < 200; ++k) EXPECT_EQ(seen.count(k), 1u) << k;
}

// With the one encoder held, a queue of 2 takes two frames; the third push waits until the
// encoder is let go.
TEST(EncoderQueue, PushWaitsWhileTheQueueIsFull) {
    std::promise<void> release;
    std::shared_future<void> released = release.get_future().share();
    std::atomic<int> started{0};
    EncoderQueue queue(1, 2, [&](const QueuedFrame&) {
        ++started;
        released.wait();
    });
    queue.push(0, kPixels);
    while (started == 0) std::this_thread::yield();  // frame 0 in hand, the queue empty
    queue.push(1, kPixels);
    queue.push(2, kPixels);
    auto third = std::async(std::launch::async, [&] { queue.push(3, kPixels); });
    EXPECT_EQ(third.wait_for(std::chrono::milliseconds(200)), std::future_status::timeout);
    EXPECT_EQ(queue.pending(), 3u);
    release.set_value();
    third.get();
    queue.drain();
    EXPECT_EQ(started, 4);
}

TEST(EncoderQueue, TheFirstErrorIsRethrownAndStopsTheRest) {
    std::atomic<int> encoded{0};
    EncoderQueue queue(1, 1, [&](const QueuedFrame& f) {
        if (f.frame == 3) throw std::runtime_error("disk full at frame 3");
        ++encoded;
    });
    bool thrown = false;
    try {
        for (uint32_t k = 0; k < 1000; ++k) queue.push(k, kPixels);
        queue.drain();
    } catch (const std::runtime_error& e) {
        thrown = true;
        EXPECT_STREQ(e.what(), "disk full at frame 3");
    }
    EXPECT_TRUE(thrown);
    EXPECT_EQ(encoded, 3);
    EXPECT_THROW(queue.drain(), std::runtime_error);
}

TEST(EncoderQueue, CapacityIsBoundedByMemory) {
    EXPECT_EQ(queueCapacity(1280 * 720 * 4, 2), 4u);
    EXPECT_EQ(queueCapacity(size_t{16384} * 16384 * 4, 8), 1u);  // 1 GiB frames: one at a time
    EXPECT_GE(encoderThreads(), 1u);
    EXPECT_LE(encoderThreads(), 8u);
}

}  // namespace
}  // namespace crystals
