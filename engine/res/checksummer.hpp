// The writer's second thread: CRC-32C of file-backed entries read beside the copy.
#pragma once

#include <cstdint>
#include <exception>
#include <filesystem>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

namespace res::detail {

// CRC-32C of the file-backed entries, computed by a second thread reading the inputs while
// the writing thread copies them (in the kernel where it can): packing then costs about one
// copy of the data instead of two. Memory sources are checksummed by the writing thread.
class Checksummer {
  public:
    struct Job {
        std::filesystem::path file;
        std::string origin;
        std::uint64_t offset = 0, size = 0;
    };
    explicit Checksummer(std::vector<Job> jobs)
        : jobs_(std::move(jobs)),
          crcs_(jobs_.size()),
          worker_([this](std::stop_token stop) { run(stop); }) {}

    // All the results, in job order, once the worker is done; rethrows its error.
    std::vector<std::uint32_t> results() {
        worker_.join();
        if (error_) std::rethrow_exception(error_);
        return crcs_;
    }

  private:
    void run(std::stop_token stop);

    std::vector<Job> jobs_;
    std::vector<std::uint32_t> crcs_;
    std::exception_ptr error_;
    std::jthread worker_;  // last: starts once the rest exists, joins first on destruction
};

}  // namespace res::detail
