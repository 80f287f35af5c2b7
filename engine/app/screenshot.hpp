// Screenshots (P or F12 in the window): the presented frame as a PNG in the working folder.
#pragma once

#include "render/screenshot_pixels.hpp"

namespace crystals {

class Log;

// Writes crystals-YYYYMMDD-HHMMSS-mmm.png, never over an earlier one, and logs its name.
void saveScreenshot(const Screenshot& shot, const Log& log);

}  // namespace crystals
