// The crystals command line parsed in a test: the options, or the message of the UsageError.
// For the tests that link crystals_cli.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "cli/options.hpp"

namespace crystals::test {

inline Options parse(std::initializer_list<const char*> args) {
    const std::vector<const char*> list(args);
    return parseOptions(list);
}

// The UsageError message, or a test failure when the arguments were accepted.
inline std::string errorOf(std::initializer_list<const char*> args) {
    const std::vector<const char*> list(args);
    try {
        parseOptions(list);
    } catch (const UsageError& e) {
        return e.what();
    }
    ADD_FAILURE() << "accepted: " << ::testing::PrintToString(list);
    return {};
}

}  // namespace crystals::test
