// crystals: parse the options, run the headless renderer or the desktop demo, and turn every
// error into one clear line and a non-zero exit.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "app/checks/compare_command.hpp"
#include "app/checks/self_check.hpp"
#include "app/headless/headless.hpp"
#include "app/window/run_window.hpp"
#include "assets/asset_export.hpp"
#include "cli/option_wording.hpp"
#include "cli/options.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "vk/instance.hpp"
#include "window/window.hpp"

#ifndef CRYSTALS_VERSION
#define CRYSTALS_VERSION "unknown"
#endif

namespace {
// Exit codes: 1 error, 2 usage, 3 validation messages, 4 no window could be opened.
constexpr int kExitNoWindow = 4;
}  // namespace

int main(int argc, char** argv) {
    using namespace crystals;
    Options options;
    try {
        options = parseOptions(std::span<const char* const>(argv + 1, argc - 1));
    } catch (const UsageError& e) {
        std::fprintf(stderr, "crystals: %s\nTry 'crystals --help'.\n", e.what());
        return 2;
    }
    if (options.help) {
        std::cout << usageText();
        return 0;
    }
    if (options.version) {
        std::cout << "crystals " CRYSTALS_VERSION "\n";
        return 0;
    }
    try {
        applyProgressVariable(options, std::getenv(kProgressVariable));
    } catch (const UsageError& e) {
        std::fprintf(stderr, "crystals: %s\nTry 'crystals --help'.\n", e.what());
        return 2;
    }
    Log log(static_cast<LogLevel>(options.logLevel));
    vk::ValidationReport report;
    int status = 1;
    try {
        if (options.compare) {
            status = runCompare(options, log);
        } else if (options.selfCheck) {
            status = runSelfCheck(options, log);
        } else if (options.exportAssets) {
            const size_t count = wordedAs(
                "--export-assets: ", [&] { return exportEmbeddedAssets(*options.exportAssets); });
            log.normal("exported " + std::to_string(count) + " assets to " + *options.exportAssets);
            status = 0;
        } else if (options.listGpus) {
            status = listDevices(options, log, report);
        } else if (options.headless || options.benchmark) {
            status = runHeadless(options, log, report);
        } else {
            const char* display = std::getenv("DISPLAY");
            const char* wayland = std::getenv("WAYLAND_DISPLAY");
            if ((!display || !*display) && (!wayland || !*wayland)) {
                log.error(
                    "no display found (DISPLAY and WAYLAND_DISPLAY are unset); --headless "
                    "renders off screen to a PNG");
                return kExitNoWindow;
            }
            status = runWindow(options, log, report);
        }
    } catch (const UsageError& e) {  // what exists refuses a value (--uniform, --effects, --gpu)
        std::fprintf(stderr, "crystals: %s\nTry 'crystals --help'.\n", e.what());
        return 2;
    } catch (const NoWindowError& e) {
        log.error(std::string(e.what()) + "; --headless renders off screen to a PNG");
        return kExitNoWindow;
    } catch (const std::exception& e) {
        log.error(e.what());
        status = 1;
    }
    if (report.messages > 0) {
        log.error("validation reported " + std::to_string(report.messages) +
                  " warning(s) or error(s)");
        return 3;
    }
    return status;
}
