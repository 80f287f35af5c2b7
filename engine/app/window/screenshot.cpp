#include "app/window/screenshot.hpp"

#include <cstdio>
#include <filesystem>

#include "app/shared/provenance.hpp"
#include "core/local_time.hpp"
#include "core/log.hpp"
#include "io/png.hpp"

namespace crystals {
namespace {

std::filesystem::path screenshotPath() {
    const LocalTime now = localTimeNow();
    char stamp[64];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &now.fields);
    char name[96];
    std::snprintf(name, sizeof name, "crystals-%s-%03d", stamp, now.millis);
    std::filesystem::path path = std::string(name) + ".png";
    for (int n = 2; std::filesystem::exists(path); ++n)
        path = std::string(name) + "-" + std::to_string(n) + ".png";
    return path;
}

}  // namespace

void saveScreenshot(const Screenshot& shot, const Log& log,
                    const std::vector<PngTextField>& provenance, uint32_t frame) {
    const std::filesystem::path path = screenshotPath();
    writePng(path, shot.width, shot.height, shot.rgba, false,
             frameFields(provenance, frame, shot.width, shot.height));
    log.normal("screenshot: wrote " + path.string() + " (" + std::to_string(shot.width) + "x" +
               std::to_string(shot.height) + ")");
}

}  // namespace crystals
