// What the resgen tool's tests share: the program, and the RES tests' files and processes.
#pragma once

#include <string>

#include "support.hpp"

namespace resgentest {

using restest::contains;
using restest::readFile;
using restest::run;
using restest::TempDir;
using restest::writeFile;

inline const std::string resgen = RESGEN_EXE;
#ifdef RESREAD_EXE
inline const std::string resread = RESREAD_EXE;
#endif

}  // namespace resgentest
