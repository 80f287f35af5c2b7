// `crystals --self-check [--gpu N]` (docs/compare.md#self-check): the golden tests' cases drawn
// on this device, each compared with its reference embedded in the program (or read from
// --references DIR); a case that differs is drawn again stage by stage (the scene, each effect,
// the overlay) to name the first stage that differs. One line per case and a verdict.
#pragma once

namespace crystals {

class Log;
struct Options;

// 0 when every case matches, 1 otherwise.
int runSelfCheck(const Options& o, const Log& log);

}  // namespace crystals
