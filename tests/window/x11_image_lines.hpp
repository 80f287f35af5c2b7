// The lines present/x11_image_present logs for the path it takes (docs/performance.md), as the
// X11 presenter's tests look for them: shared memory, or XPutImage forced by CRYSTALS_X11_SHM=0.
#pragma once

namespace crystals::test {

inline constexpr const char* kShmLine = "[info] X11 images: MIT-SHM shared memory, two segments\n";
inline constexpr const char* kForcedPutImageLine =
    "[info] X11 images: XPutImage through the X connection (CRYSTALS_X11_SHM=0)\n";

}  // namespace crystals::test
