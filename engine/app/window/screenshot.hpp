// Screenshots (P or F12 in the window): the presented frame as a PNG in the working folder.
#pragma once

#include <cstdint>
#include <vector>

#include "io/png_text.hpp"
#include "render/screenshot_pixels.hpp"

namespace crystals {

class Log;

// Writes crystals-YYYYMMDD-HHMMSS-mmm.png, never over an earlier one, and logs its name.
// `provenance`: what drew it (app/shared/provenance.hpp), without the frame's own fields.
void saveScreenshot(const Screenshot& shot, const Log& log,
                    const std::vector<PngTextField>& provenance, uint32_t frame);

}  // namespace crystals
