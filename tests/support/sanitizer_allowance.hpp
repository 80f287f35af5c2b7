// How much slower the program under test may be when the sanitize preset built it: ASan and
// UBSan slow every allocation and check, and LeakSanitizer scans the heap and symbolises what
// it found when the program exits, which adds about a second to every exit (docs/sanitizers.md).
// Only limits that the sanitizers stretch by design use it: how long an exit takes, how much
// CPU a paused window uses. The release tree keeps the limits the issues name.
#pragma once

namespace crystals::test {

#ifdef CRYSTALS_SANITIZED
inline constexpr double kSanitizerAllowance = 4.0;
#else
inline constexpr double kSanitizerAllowance = 1.0;
#endif

}  // namespace crystals::test
