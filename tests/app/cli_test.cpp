// The crystals program's bad inputs and its contract on the command line: each error names
// the option, file or entry at fault and exits non-zero, before any rendering when it can.
#include <gtest/gtest.h>

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "render/golden_cases.hpp"

namespace fs = std::filesystem;
using crystals::test::readFile;
using crystals::test::runProgram;

namespace {

struct Result {
    int status;
    std::string output;  // stdout and stderr
};

fs::path work() {
    fs::path dir = fs::current_path() / "cli-work";
    fs::create_directories(dir);
    return dir;
}

Result run(std::vector<std::string> args) {
    static int counter = 0;
    args.insert(args.begin(), CRYSTALS_BIN);
    const std::string log = (work() / ("run" + std::to_string(counter++) + ".log")).string();
    int status = runProgram(args, log);
    return {status, readFile(log)};
}

Result headless(std::vector<std::string> args) {
    std::vector<std::string> all = {"--headless", "--validate", "--gpu",
                                    "llvmpipe",   "--size",     "64x36"};
    all.insert(all.end(), args.begin(), args.end());
    return run(all);
}

void writeFile(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// An archive holding `entry` with `bytes`, packed by the real resgen.
fs::path archiveWith(const std::string& entry, const std::string& bytes) {
    const fs::path root = work() / "archive-src" / fs::path(entry).stem();
    fs::remove_all(root);
    fs::create_directories((root / entry).parent_path());
    writeFile(root / entry, bytes);
    const fs::path out = work() / (fs::path(entry).filename().string() + ".res");
    const std::string log = (work() / "resgen.log").string();
    EXPECT_EQ(runProgram({RESGEN_BIN, "-o", out.string(), "-C", root.string(), entry}, log), 0)
        << readFile(log);
    return out;
}

#define EXPECT_CONTAINS(haystack, needle) \
    EXPECT_NE((haystack).find(needle), std::string::npos) << (haystack)

TEST(Cli, UnknownOptionIsAUsageError) {
    auto r = run({"--bogus"});
    EXPECT_EQ(r.status, 2);
    EXPECT_CONTAINS(r.output, "--bogus");
}

TEST(Cli, UnknownEffectListsTheValidOnes) {
    auto r = headless({"--effects", "sepia"});
    EXPECT_NE(r.status, 0);
    EXPECT_CONTAINS(r.output, "sepia");
    EXPECT_CONTAINS(r.output, "invert");
    EXPECT_CONTAINS(r.output, "blur");
}

TEST(Cli, ZeroSizeIsAUsageError) {
    auto r = run({"--headless", "--size", "0x0"});
    EXPECT_EQ(r.status, 2);
    EXPECT_CONTAINS(r.output, "--size");
}

TEST(Cli, SizeBeyondTheDeviceLimitNamesIt) {
    auto r = headless({"--size", "40000x40000", "--out", (work() / "huge.png").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "--size 40000x40000");
    EXPECT_CONTAINS(r.output, "up to");
}

TEST(Cli, MsaaNotAPowerOfTwoIsAUsageError) {
    auto r = run({"--headless", "--msaa", "3"});
    EXPECT_EQ(r.status, 2);
    EXPECT_CONTAINS(r.output, "--msaa");
}

TEST(Cli, MsaaAboveTheMaximumWarnsAndUsesTheLargest) {
    auto r = headless({"--msaa", "64", "--out", (work() / "msaa.png").string()});
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_CONTAINS(r.output, "[warning]");
    EXPECT_CONTAINS(r.output, "supported: 1, 4");
    EXPECT_TRUE(fs::exists(work() / "msaa.png"));
}

TEST(Cli, UnwritableOutputFailsBeforeRendering) {
    auto r = headless({"-l", "0", "--out", "/nonexistent-folder/x.png"});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "/nonexistent-folder/x.png");
    EXPECT_EQ(r.output.find("device:"), std::string::npos) << "a device was created: " << r.output;
}

TEST(Cli, MissingAssetsArchiveNamesIt) {
    auto r = headless({"--assets", "/nonexistent.res", "--out", (work() / "a.png").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "/nonexistent.res");
}

TEST(Cli, CorruptMeshEntryNamesTheEntry) {
    auto archive = archiveWith("meshes/emerald.obj", "v 1 2 3\nf 1 2 9\n");
    auto r = headless({"--assets", archive.string(), "--out", (work() / "b.png").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "meshes/emerald.obj");
}

TEST(Cli, CorruptProgramEntriesNameTheEntry) {
    auto spirv = archiveWith("programs/crystal.vert.spv", "not spir-v at all, clearly");
    auto r = headless({"--assets", spirv.string(), "--out", (work() / "c.png").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "programs/crystal.vert.spv");

    auto reflect = archiveWith("programs/skybox.reflect", "crystals-reflection 1\nnonsense\n");
    r = headless({"--assets", reflect.string(), "--out", (work() / "d.png").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "programs/skybox.reflect");
}

TEST(Cli, CorruptSkyboxFaceNamesTheEntry) {
    auto archive = archiveWith("textures/skybox/top.png", "\x89PNG but not really");
    auto r = headless({"--assets", archive.string(), "--out", (work() / "e.png").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "textures/skybox/top.png");
}

TEST(Cli, NoDriverSaysWhichPackageProvidesOne) {
    const fs::path icd = work() / "no-driver.json";
    writeFile(icd, "{}");
    setenv("VK_ICD_FILENAMES", icd.c_str(), 1);
    setenv("VK_DRIVER_FILES", icd.c_str(), 1);
    auto r = run({"--headless", "--out", (work() / "f.png").string()});
    unsetenv("VK_ICD_FILENAMES");
    unsetenv("VK_DRIVER_FILES");
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "mesa-vulkan-drivers");
}

// Without the Vulkan loader: the program opens libvulkan.so.1 at run time, so it starts and
// names the packages. The loader is hidden in a private mount namespace (root only: CI runs
// as root), by mounting /dev/null over the file this process's own dlopen resolves to.
TEST(Cli, NoVulkanLoaderNamesThePackages) {
    void* loader = dlopen("libvulkan.so.1", RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(loader, nullptr) << "this machine has no Vulkan loader to hide";
    Dl_info info{};
    ASSERT_NE(dladdr(dlsym(loader, "vkGetInstanceProcAddr"), &info), 0);
    const std::string path = fs::canonical(info.dli_fname).string();
    dlclose(loader);
    if (geteuid() != 0) GTEST_SKIP() << "hiding " << path << " needs root (unshare -m)";
    const fs::path out = work() / "no-loader.png";
    fs::remove(out);
    const auto r = run({"--headless", "--out", out.string()});  // first, with the loader
    ASSERT_EQ(r.status, 0) << r.output;
    fs::remove(out);
    const std::string log = (work() / "no-loader.log").string();
    const int status = runProgram(
        {"/usr/bin/unshare", "-m", "/bin/sh", "-c", "mount --bind /dev/null \"$0\" && exec \"$@\"",
         path, CRYSTALS_BIN, "--headless", "--out", out.string()},
        log);
    const std::string output = readFile(log);
    EXPECT_EQ(status, 1) << output;
    EXPECT_CONTAINS(output, "no Vulkan loader found (libvulkan.so.1)");
    EXPECT_CONTAINS(output, "libvulkan1");
    EXPECT_CONTAINS(output, "mesa-vulkan-drivers");
    EXPECT_FALSE(fs::exists(out));
}

// The window's own options do nothing off screen, and the run says so (scripts/run passes the
// same options to its headless fallback, so they are not an error).
TEST(Cli, WindowOptionsOffScreenAreNamedAsIgnored) {
    const fs::path out = work() / "window-options.png";
    const auto r = headless({"-f", "--vsync", "off", "--present", "x11", "--out", out.string()});
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_CONTAINS(r.output,
                    "[warning] -f, --vsync, --present: for the window; ignored off screen");
    EXPECT_TRUE(fs::exists(out));
    EXPECT_EQ(headless({"--out", out.string()}).output.find("[warning]"), std::string::npos);
}

TEST(Cli, UnknownGpuIndexIsNamed) {
    auto r = run({"--headless", "--gpu", "99", "--out", (work() / "g.png").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "--gpu 99");
}

TEST(Cli, ListGpusShowsLavapipe) {
    auto r = run({"--list-gpus"});
    EXPECT_EQ(r.status, 0);
    EXPECT_CONTAINS(r.output, "llvmpipe");
    EXPECT_CONTAINS(r.output, "cpu");
    EXPECT_CONTAINS(r.output, "Vulkan 1.");
}

TEST(Cli, PatternWritesEveryFrameQuietlyWhenNotATerminal) {
    const fs::path dir = work() / "seq";
    fs::remove_all(dir);
    fs::create_directories(dir);
    auto r = headless({"--frames", "3", "--out", (dir / "frame-%02d.png").string()});
    EXPECT_EQ(r.status, 0) << r.output;
    for (const char* name : {"frame-00.png", "frame-01.png", "frame-02.png"})
        EXPECT_TRUE(fs::exists(dir / name)) << name;
    EXPECT_FALSE(fs::exists(dir / "frame-03.png"));
    EXPECT_EQ(r.output.find("frames/s"), std::string::npos) << "progress shown off a terminal";
}

TEST(Cli, BenchmarkPrintsOneJsonObject) {
    auto r = run({"--benchmark", "--gpu", "llvmpipe", "--frames", "5", "--size", "64x36",
                  "--effects", "blur", "-l", "3"});
    EXPECT_EQ(r.status, 0) << r.output;
    for (const char* key : {"\"frames\": 5", "\"mean_ms\"", "\"median_ms\"", "\"p95_ms\"",
                            "\"p99_ms\"", "\"fps\"", "\"first_frame_ms\"", "\"width\": 64",
                            "\"height\": 36", "\"effects\": \"blur\"", "\"device\""})
        EXPECT_CONTAINS(r.output, key);
}

TEST(Cli, WithoutDisplayTheWindowSaysSoAndHowToRenderHeadless) {
    const char* display = std::getenv("DISPLAY");
    std::string saved = display ? display : "";
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    auto r = run({});
    if (!saved.empty()) setenv("DISPLAY", saved.c_str(), 1);
    EXPECT_EQ(r.status, 4);
    EXPECT_CONTAINS(r.output, "no display");
    EXPECT_CONTAINS(r.output, "--headless");
}

}  // namespace
