// The pipeline cache across devices that report different pipelineCacheUUIDs: two emulated
// devices (the NVIDIA and the AMD profiles) in one cache folder keep a file each, keyed by
// vendor, device and UUID; one device's cache put in the other's place is ignored with one
// warning naming the other driver, and the run rewrites a good cache of its own.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/process.hpp"
#include "support/temp_dir.hpp"
#include "support/text_search.hpp"

namespace fs = std::filesystem;
namespace t = crystals::test;

namespace {

using t::occurrences;
using t::readFile;

class CacheAcrossDevices : public testing::Test {
  protected:
    fs::path cacheDir() const { return dir_.path() / "cache" / "crystals"; }

    // One frame under the profile file, the cache in the test's folder; the run's output.
    std::string runUnder(const std::string& profile) {
        return runWith(std::string(CRYSTALS_PROFILES) + "/" + profile + ".profile");
    }
    std::string runWith(const fs::path& profile) {
        const fs::path log = dir_.path() / ("run" + std::to_string(runs_++) + ".log");
        t::SpawnOptions o;
        o.cwd = dir_.path();
        o.log = log;
        o.env = {{"XDG_DATA_HOME", CRYSTALS_PROFILE_LAYER_HOME},
                 {"CRYSTALS_DEVICE_PROFILE_STACK", "1"},
                 {"CRYSTALS_DEVICE_PROFILE", profile.string()},
                 {"XDG_CACHE_HOME", (dir_.path() / "cache").string()}};
        const int status = t::run({CRYSTALS_BIN, "--headless", "--validate", "--size", "160x90",
                                   "--out", (dir_.path() / "f.png").string()},
                                  o);
        const std::string out = readFile(log);
        EXPECT_EQ(status, 0) << out;
        EXPECT_EQ(out.find("device profile:"), std::string::npos) << out;
        return out;
    }

    // The cache files in the folder, by name.
    std::vector<fs::path> cacheFiles() const {
        std::vector<fs::path> files;
        if (fs::exists(cacheDir()))
            for (const auto& e : fs::directory_iterator(cacheDir()))
                if (e.path().extension() == ".bin") files.push_back(e.path());
        std::sort(files.begin(), files.end());
        return files;
    }

    // The NVIDIA profile after a driver update: the same device, another pipelineCacheUUID.
    fs::path updatedDriverProfile() const {
        std::ifstream in(std::string(CRYSTALS_PROFILES) + "/nvidia_rtx_4070.profile");
        const fs::path updated = dir_.path() / "nvidia_updated.profile";
        std::ofstream out(updated);
        std::string line;
        int replaced = 0;
        while (std::getline(in, line)) {
            if (line.rfind("pipeline-cache-uuid ", 0) == 0) {
                line = "pipeline-cache-uuid 00112233445566778899aabbccddeeff";
                ++replaced;
            }
            out << line << '\n';
        }
        EXPECT_EQ(replaced, 1) << "the NVIDIA profile has no pipeline-cache-uuid line";
        return updated;
    }

  private:
    t::TempDir dir_;
    int runs_ = 0;
};

TEST_F(CacheAcrossDevices, EachDeviceKeepsItsOwnAndRefusesTheOthers) {
    std::string out = runUnder("nvidia_rtx_4070");
    ASSERT_EQ(cacheFiles().size(), 1u) << out;
    const fs::path nvidia = cacheFiles()[0];
    EXPECT_NE(nvidia.filename().string().find("pipelines-10de-"), std::string::npos) << nvidia;

    // The second device neither reads nor warns about the first one's file: it has its own.
    out = runUnder("amd_rx_580_radv");
    EXPECT_EQ(out.find("pipeline cache: read"), std::string::npos) << out;
    EXPECT_EQ(out.find("ignored"), std::string::npos) << out;
    ASSERT_EQ(cacheFiles().size(), 2u) << out;
    fs::path amd;
    for (const fs::path& f : cacheFiles())
        if (f != nvidia) amd = f;
    EXPECT_NE(amd.filename().string().find("pipelines-1002-"), std::string::npos) << amd;
    const std::string nvidiaBytes = readFile(nvidia);
    EXPECT_NE(nvidiaBytes, readFile(amd)) << "two devices' caches with the same header";

    // Each reads its own again.
    out = runUnder("amd_rx_580_radv");
    EXPECT_NE(out.find("pipeline cache: read"), std::string::npos) << out;

    // The NVIDIA cache in the AMD one's place: one warning, naming the other device, then a
    // good cache of the AMD device's own written over it.
    fs::copy_file(nvidia, amd, fs::copy_options::overwrite_existing);
    out = runUnder("amd_rx_580_radv");
    EXPECT_EQ(occurrences(out, "[warning]"), 1u) << out;
    EXPECT_NE(out.find("written by another device: vendor 0x10de"), std::string::npos) << out;
    EXPECT_NE(readFile(amd), nvidiaBytes) << "the foreign cache was left in place";
    out = runUnder("amd_rx_580_radv");
    EXPECT_NE(out.find("pipeline cache: read"), std::string::npos) << out;
    EXPECT_EQ(out.find("[warning]"), std::string::npos) << out;
}

// A driver update changes the UUID, not the device: the new driver keeps a file of its own, and
// the old driver's cache under the new one's name is refused as another driver's.
TEST_F(CacheAcrossDevices, ADriverUpdateRefusesTheOldDriversCache) {
    std::string out = runUnder("nvidia_rtx_4070");
    ASSERT_EQ(cacheFiles().size(), 1u) << out;
    const fs::path old = cacheFiles()[0];
    const fs::path updated = updatedDriverProfile();
    out = runWith(updated);
    EXPECT_EQ(out.find("[warning]"), std::string::npos) << out;
    ASSERT_EQ(cacheFiles().size(), 2u) << out;
    fs::path now;
    for (const fs::path& f : cacheFiles())
        if (f != old) now = f;
    EXPECT_NE(now.filename().string().find("00112233445566778899aabbccddeeff"), std::string::npos)
        << now;

    fs::copy_file(old, now, fs::copy_options::overwrite_existing);
    out = runWith(updated);
    EXPECT_EQ(occurrences(out, "[warning]"), 1u) << out;
    EXPECT_NE(out.find("written by another driver"), std::string::npos) << out;
    out = runWith(updated);
    EXPECT_NE(out.find("pipeline cache: read"), std::string::npos) << out;
    EXPECT_EQ(out.find("[warning]"), std::string::npos) << out;
}

}  // namespace
