#include "files/error.hpp"

#include "core/errno_text.hpp"

namespace files {

void fail(const std::string& subject, const std::string& step, int err) {
    std::string cause = crystals::errnoText(err);
    throw Error(subject + ": " + step + ": " + cause, cause);
}

}  // namespace files
