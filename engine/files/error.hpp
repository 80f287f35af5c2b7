// The files layer's failures: crystals::Error (so the engine's and resgen's handlers catch them
// as before), with the bare cause kept apart for a caller that words its own message.
#pragma once

#include <string>

#include "core/error.hpp"

namespace files {

class Error : public crystals::Error {
  public:
    // `what`: the whole message, naming the file ("out.res: cannot stat: Permission denied");
    // `cause`: its reason alone ("Permission denied").
    Error(const std::string& what, std::string cause)
        : crystals::Error(what), cause_(std::move(cause)) {}
    explicit Error(const std::string& what) : Error(what, what) {}
    const std::string& cause() const noexcept { return cause_; }

  private:
    std::string cause_;
};

// Throws "SUBJECT: STEP: <errno text>", its cause the errno text.
[[noreturn]] void fail(const std::string& subject, const std::string& step, int err);

}  // namespace files
