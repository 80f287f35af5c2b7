// BandWorkers (engine/core/band_workers): every index of a run is done exactly once, in bands that
// follow each other, on as many threads as bands, and the object runs again and again.
#include "core/band_workers.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

namespace crystals {
namespace {

TEST(BandWorkers, EachIndexOnceInContiguousBands) {
    for (unsigned bands : {1u, 2u, 3u, 4u}) {
        BandWorkers workers(bands);
        for (uint32_t count : {0u, 1u, 2u, 7u, 720u}) {
            std::vector<std::atomic<int>> done(count);
            std::mutex mutex;
            std::vector<std::pair<uint32_t, uint32_t>> ranges;
            workers.run(count, [&](uint32_t begin, uint32_t end) {
                for (uint32_t i = begin; i < end; ++i) ++done[i];
                std::lock_guard lock(mutex);
                ranges.emplace_back(begin, end);
            });
            for (uint32_t i = 0; i < count; ++i)
                ASSERT_EQ(done[i].load(), 1) << bands << " bands, index " << i << " of " << count;
            EXPECT_LE(ranges.size(), bands);
            uint32_t covered = 0;
            for (const auto& [begin, end] : ranges) covered += end - begin;
            EXPECT_EQ(covered, count);
        }
    }
}

TEST(BandWorkers, BandsRunOnThreadsOfTheirOwn) {
    BandWorkers workers(3);
    std::mutex mutex;
    std::set<std::thread::id> threads;
    workers.run(300, [&](uint32_t, uint32_t) {
        std::lock_guard lock(mutex);
        threads.insert(std::this_thread::get_id());
    });
    EXPECT_EQ(threads.size(), 3u);
    EXPECT_TRUE(threads.count(std::this_thread::get_id())) << "the caller does the first band";
}

TEST(BandWorkers, RunsAgainAfterEachRun) {
    BandWorkers workers(2);
    std::atomic<uint64_t> sum{0};
    for (int run = 0; run < 1000; ++run)
        workers.run(10, [&](uint32_t begin, uint32_t end) {
            for (uint32_t i = begin; i < end; ++i) sum += i;
        });
    EXPECT_EQ(sum.load(), 1000u * 45u);
}

}  // namespace
}  // namespace crystals
