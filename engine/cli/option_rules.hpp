// The rules between options: combinations that are usage errors although each value is valid.
#pragma once

namespace crystals {

struct Options;

// Throws UsageError for --script off screen, and for a single --out in the window without
// --frames (which frame would it be?).
void checkOptionRules(const Options& options);

}  // namespace crystals
