#include "app/screenshot.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "core/log.hpp"
#include "io/png.hpp"

namespace crystals {
namespace {

std::filesystem::path screenshotPath() {
    using namespace std::chrono;
    const auto now = system_clock::now();
    const std::time_t seconds = system_clock::to_time_t(now);
    const auto ms = duration_cast<milliseconds>(now.time_since_epoch()).count() % 1000;
    std::tm local{};
    localtime_r(&seconds, &local);
    char stamp[64];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
    char name[96];
    std::snprintf(name, sizeof name, "crystals-%s-%03d", stamp, static_cast<int>(ms));
    std::filesystem::path path = std::string(name) + ".png";
    for (int n = 2; std::filesystem::exists(path); ++n)
        path = std::string(name) + "-" + std::to_string(n) + ".png";
    return path;
}

}  // namespace

void saveScreenshot(const Screenshot& shot, const Log& log) {
    const std::filesystem::path path = screenshotPath();
    writePng(path, shot.width, shot.height, shot.rgba, false);
    log.normal("screenshot: wrote " + path.string() + " (" + std::to_string(shot.width) + "x" +
               std::to_string(shot.height) + ")");
}

}  // namespace crystals
