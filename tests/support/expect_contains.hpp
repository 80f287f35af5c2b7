// EXPECT_CONTAINS(text, part): `text` (a string, a string_view or a C string) holds `part`;
// when it does not, the failure shows both.
#pragma once

#include <gtest/gtest.h>

#include <string>

#define EXPECT_CONTAINS(text, part)                            \
    EXPECT_NE(std::string(text).find(part), std::string::npos) \
        << "\"" << (text) << "\" lacks \"" << (part) << "\""
