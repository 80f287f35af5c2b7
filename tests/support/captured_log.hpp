// A Log whose lines are collected in memory, for the tests that run engine code in their own
// process (the Vulkan layer's validation messages, what an output or presenter logs) and read
// them back.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/log.hpp"
#include "core/non_copyable.hpp"

namespace crystals::test {

class CapturedLog : NonMovable {
  public:
    explicit CapturedLog(LogLevel threshold = LogLevel::Warning)
        : file_(open_memstream(&text_, &size_)), log_(threshold, file_) {}
    ~CapturedLog() {
        std::fclose(file_);
        std::free(text_);
    }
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
