// glslang's info logs reworded to name the user's files, and the errors they add up to.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace glsl::detail {

struct Messages {
    std::vector<std::string> errors, warnings;
};

// The files of a program, as its messages name them.
struct StagePaths {
    const std::string& vertex;
    const std::string& fragment;
    std::string both() const { return vertex + " + " + fragment; }
};

// "ERROR: 0:12: 'foo' : undeclared identifier" -> "PATH:12: 'foo' : undeclared identifier".
// Messages without a location become "PATH: message"; the summary lines are dropped.
void collectLog(std::string_view log, const std::string& path, Messages& out);

// Unless ok, throws CompileError with the errors collected, or with `fallback` when there are
// none.
void throwUnless(bool ok, const Messages& messages, const std::string& fallback);

}  // namespace glsl::detail
