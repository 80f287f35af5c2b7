#include "core/band_workers.hpp"

namespace crystals {

BandWorkers::BandWorkers(unsigned bands) : bands_(bands < 1 ? 1 : bands) {
    for (unsigned band = 1; band < bands_; ++band)
        threads_.emplace_back([this, band] { serve(band); });
}

BandWorkers::~BandWorkers() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    started_.notify_all();
    for (std::thread& t : threads_) t.join();
}

void BandWorkers::doBand(unsigned band) const {
    const uint32_t begin = uint32_t(uint64_t(count_) * band / bands_);
    const uint32_t end = uint32_t(uint64_t(count_) * (band + 1) / bands_);
    if (begin < end) (*work_)(begin, end);
}

void BandWorkers::run(uint32_t count, const std::function<void(uint32_t, uint32_t)>& work) {
    {
        std::lock_guard lock(mutex_);
        work_ = &work;
        count_ = count;
        pending_ = unsigned(threads_.size());
        ++generation_;
    }
    started_.notify_all();
    doBand(0);
    std::unique_lock lock(mutex_);
    finished_.wait(lock, [&] { return pending_ == 0; });
    work_ = nullptr;
}

void BandWorkers::serve(unsigned band) {
    uint64_t seen = 0;
    std::unique_lock lock(mutex_);
    for (;;) {
        started_.wait(lock, [&] { return stopping_ || generation_ != seen; });
        if (stopping_) return;
        seen = generation_;
        lock.unlock();
        doBand(band);  // count_ and work_ stay as they are until every band is done
        lock.lock();
        if (--pending_ == 0) finished_.notify_one();
    }
}

}  // namespace crystals
