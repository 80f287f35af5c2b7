#include "files/error.hpp"

#include <cstring>

namespace files {

std::string errnoText(int err) {
    return std::strerror(err);
}

void fail(const std::string& subject, const std::string& step, int err) {
    std::string cause = errnoText(err);
    throw Error(subject + ": " + step + ": " + cause, cause);
}

}  // namespace files
