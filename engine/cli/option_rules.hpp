// The rules between options: combinations that are usage errors although each value is valid.
#pragma once

namespace crystals {

struct Options;

// Throws UsageError for --script off screen, --out with --benchmark, a video or a single --out
// in the window without --frames (which frame would it be?), and --first-frame with one PNG.
void checkOptionRules(const Options& options);

}  // namespace crystals
