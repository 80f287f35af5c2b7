// An upper bound on the tokens a source becomes once its macros are expanded, computed without
// expanding them: a few hundred bytes of nested #defines can expand to gigabytes, and glslang's
// preprocessor has no limit of its own.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace glsl::detail {

// At most this many tokens (as the bound counts them: "+=" is two) after macro expansion: six
// times the densest code kMaxSourceBytes holds (11,000). glslang took 10 s and 300 MB over
// 557,000 tokens of dense code on a loaded 2-core machine; a 700-byte bomb of 26 nested
// doubling #defines would make 400 million.
inline constexpr uint64_t kMaxExpandedTokens = 65536;

// The bound, saturated just above `limit`; nullopt when the macros are too entangled to bound
// within a fixed amount of work (4 million steps, calls and macros nested 256 deep).
// Each object-like macro costs its body's expanded tokens; a function-like one a constant plus,
// per parameter, its uses times the argument's expanded tokens; an expansion that may end with
// a function-like macro's name, followed by "(", is charged as the costliest function-like
// macro it may be (a parameter: any of those its pasted neighbours fit).
std::optional<uint64_t> expandedTokenBound(std::string_view source, uint64_t limit);

}  // namespace glsl::detail
