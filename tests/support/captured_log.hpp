// A Log whose lines are collected in memory, for the tests that run the engine's Vulkan layer in
// their own process: validation messages are logged there, and the test reads them back.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/log.hpp"

namespace crystals::test {

class CapturedLog {
  public:
    CapturedLog() : file_(open_memstream(&text_, &size_)), log_(LogLevel::Warning, file_) {}
    ~CapturedLog() {
        std::fclose(file_);
        std::free(text_);
    }
    CapturedLog(const CapturedLog&) = delete;
    CapturedLog& operator=(const CapturedLog&) = delete;
    const Log& log() const { return log_; }
    std::string text() const {
        std::fflush(file_);
        return std::string(text_, size_);
    }

  private:
    char* text_ = nullptr;
    size_t size_ = 0;
    std::FILE* file_;
    Log log_;
};

}  // namespace crystals::test
