// `crystals --compare EXPECTED ACTUAL` (docs/compare.md): each pair's figures and verdict on
// standard output, its heat map under --diff, the report under --report.
#pragma once

namespace crystals {

class Log;
struct Options;

// 0 when every pair matches, 1 when any differs or is missing. Throws crystals::Error when the
// outputs cannot be written, UsageError for paths that cannot be compared (neither exists, a
// file against a folder).
int runCompare(const Options& o, const Log& log);

}  // namespace crystals
