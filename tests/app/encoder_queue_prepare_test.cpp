// The encoder queue's Prepare step (a PNG sequence filters its rows there): what the encoders get
// is what Prepare made of the pushed pixels, on the pushing thread; a Prepare that throws fails
// that push alone, and the queue goes on with the next frames.
#include <gtest/gtest.h>

#include <stdexcept>
#include <thread>
#include <vector>

#include "app/headless/encoder_queue.hpp"

namespace crystals {
namespace {

TEST(EncoderQueuePrepare, EncodersGetWhatPrepareMadeOnThePushingThread) {
    const std::thread::id pusher = std::this_thread::get_id();
    std::vector<std::vector<uint8_t>> encoded;
    EncoderQueue queue(
        1, 2, [&](const QueuedFrame& f) { encoded.push_back(f.bytes); },
        EncoderQueue::Priority::Normal,
        [&](std::span<const uint8_t> rgba, std::vector<uint8_t>& into) {
            EXPECT_EQ(std::this_thread::get_id(), pusher);
            into.assign(rgba.rbegin(), rgba.rend());  // any transformation: reversed
            into.push_back(uint8_t(rgba.size()));
        });
    const std::vector<uint8_t> pixels = {1, 2, 3, 4, 5, 6};
    for (uint32_t k = 0; k < 10; ++k) queue.push(k, pixels);
    queue.drain();
    ASSERT_EQ(encoded.size(), 10u);
    for (const auto& bytes : encoded) EXPECT_EQ(bytes, (std::vector<uint8_t>{6, 5, 4, 3, 2, 1, 6}));
}

TEST(EncoderQueuePrepare, APrepareThatThrowsFailsThatPushOnly) {
    std::vector<uint32_t> frames;
    EncoderQueue queue(
        1, 2, [&](const QueuedFrame& f) { frames.push_back(f.frame); },
        EncoderQueue::Priority::Normal,
        [](std::span<const uint8_t> rgba, std::vector<uint8_t>& into) {
            if (rgba.empty()) throw std::runtime_error("nothing to prepare");
            into.assign(rgba.begin(), rgba.end());
        });
    const std::vector<uint8_t> pixels = {7, 8};
    queue.push(0, pixels);
    EXPECT_THROW(queue.push(1, {}), std::runtime_error);
    queue.push(2, pixels);
    queue.drain();
    EXPECT_EQ(frames, (std::vector<uint32_t>{0, 2}));
}

}  // namespace
}  // namespace crystals
