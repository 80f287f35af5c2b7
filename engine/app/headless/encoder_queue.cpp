#include "app/headless/encoder_queue.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>

namespace crystals {
namespace {

// Nice 10 for the calling thread only (on Linux a thread's nice value is its own): a tenth of
// the CPU of a nice 0 thread when they compete. Elsewhere, or when refused, the thread keeps
// its priority, which only costs speed.
void runInBackground() {
#ifdef __linux__
    const pid_t thread = ::gettid();
    ::setpriority(PRIO_PROCESS, id_t(thread), ::getpriority(PRIO_PROCESS, id_t(thread)) + 10);
#endif
}

}  // namespace

EncoderQueue::EncoderQueue(unsigned threads, size_t capacity, Encode encode, Priority priority,
                           Prepare prepare)
    : encode_(std::move(encode)),
      prepare_(std::move(prepare)),
      capacity_(std::max<size_t>(capacity, 1)) {
    for (unsigned i = 0; i < std::max(threads, 1u); ++i)
        threads_.emplace_back([this, priority] { work(priority); });
}

EncoderQueue::~EncoderQueue() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
        waiting_.clear();
    }
    wake_.notify_all();
    for (std::thread& t : threads_) t.join();
}

void EncoderQueue::rethrowFailure() {
    if (failure_) std::rethrow_exception(failure_);
}

void EncoderQueue::push(uint32_t frame, std::span<const uint8_t> rgba) {
    std::unique_lock lock(mutex_);
    wake_.wait(lock, [&] { return failure_ || waiting_.size() < capacity_; });
    rethrowFailure();
    std::vector<uint8_t> buffer;
    if (!spare_.empty()) {
        buffer = std::move(spare_.back());
        spare_.pop_back();
    }
    lock.unlock();
    // Outside the lock: the encoders go on meanwhile.
    try {
        if (prepare_)
            prepare_(rgba, buffer);
        else
            buffer.assign(rgba.begin(), rgba.end());
    } catch (...) {
        lock.lock();
        spare_.push_back(std::move(buffer));
        throw;
    }
    lock.lock();
    waiting_.push_back({frame, std::move(buffer)});
    wake_.notify_all();
}

void EncoderQueue::drain() {
    std::unique_lock lock(mutex_);
    wake_.wait(lock, [&] { return failure_ || (waiting_.empty() && inHand_ == 0); });
    rethrowFailure();
}

size_t EncoderQueue::pending() const {
    std::lock_guard lock(mutex_);
    return waiting_.size() + inHand_;
}

void EncoderQueue::work(Priority priority) {
    if (priority == Priority::Background) runInBackground();
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return stop_ || !waiting_.empty(); });
        if (stop_) return;
        QueuedFrame job = std::move(waiting_.front());
        waiting_.pop_front();
        ++inHand_;
        wake_.notify_all();  // room for push
        lock.unlock();
        std::exception_ptr error;
        try {
            encode_(job);
        } catch (...) {
            error = std::current_exception();
        }
        lock.lock();
        --inHand_;
        if (error && !failure_) failure_ = error;
        if (failure_) waiting_.clear();  // nothing more is written after a failure
        spare_.push_back(std::move(job.bytes));
        wake_.notify_all();
    }
}

unsigned encoderThreads() {
    return std::clamp(std::thread::hardware_concurrency(), 1u, 8u);
}

size_t queueCapacity(size_t frameBytes, unsigned threads) {
    constexpr size_t kBudget = size_t{64} << 20;
    return std::clamp<size_t>(kBudget / std::max<size_t>(frameBytes, 1), 1, size_t{2} * threads);
}

}  // namespace crystals
