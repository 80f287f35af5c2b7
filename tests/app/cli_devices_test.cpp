// The device on the command line: no driver or no Vulkan loader (the packages named), --gpu
// and --list-gpus, the device's limits on --size and --msaa.
#include "cli_fixture.hpp"

namespace {

using namespace cli_tests;

TEST_F(Cli, SizeBeyondTheDeviceLimitNamesIt) {
    expectExit(headless({"--size", "40000x40000", "--out", (work() / "huge.png").string()}), 2,
               {"--size 40000x40000", "up to"});
}

TEST_F(Cli, MsaaNotAPowerOfTwoIsAUsageError) {
    expectExit(run({"--headless", "--msaa", "3"}), 2, {"--msaa"});
}

TEST_F(Cli, MsaaAboveTheMaximumWarnsAndUsesTheLargest) {
    auto r = headless({"--msaa", "64", "--out", (work() / "msaa.png").string()});
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_CONTAINS(r.output, "[warning]");
    EXPECT_CONTAINS(r.output, "supported: 1, 4");
    EXPECT_TRUE(fs::exists(work() / "msaa.png"));
}

// A count the device lacks below its maximum rounds up: lavapipe offers 1 and 4, and a user
// asking for 2 wants anti-aliasing, not none.
TEST_F(Cli, MsaaBetweenSupportedCountsRoundsUp) {
    auto r = headless({"--msaa", "2", "--out", (work() / "msaa2.png").string()});
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_CONTAINS(r.output, "[warning] --msaa 2 is not supported");
    EXPECT_CONTAINS(r.output, "supported: 1, 4); using 4");
    auto four = headless({"--msaa", "4", "--out", (work() / "msaa4.png").string()});
    EXPECT_EQ(four.status, 0) << four.output;
    EXPECT_EQ(four.output.find("[warning]"), std::string::npos) << four.output;
    const std::string two = readFile(work() / "msaa2.png");
    EXPECT_FALSE(two.empty());
    EXPECT_TRUE(two == readFile(work() / "msaa4.png")) << "--msaa 2 differs from --msaa 4";
}

TEST_F(Cli, NoDriverSaysWhichPackageProvidesOne) {
    const fs::path icd = work() / "no-driver.json";
    writeFile(icd, "{}");
    expectExit(run({"--headless", "--out", (work() / "f.png").string()},
                   {{"VK_ICD_FILENAMES", icd.string()}, {"VK_DRIVER_FILES", icd.string()}}),
               1, {"mesa-vulkan-drivers"});
}

// Without the Vulkan loader: the program opens libvulkan.so.1 at run time, so it starts and
// names the packages. The loader is hidden in a private mount namespace (root only: CI runs
// as root), by mounting /dev/null over the file this process's own dlopen resolves to.
TEST_F(Cli, NoVulkanLoaderNamesThePackages) {
    void* loader = dlopen("libvulkan.so.1", RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(loader, nullptr) << "this machine has no Vulkan loader to hide";
    Dl_info info{};
    ASSERT_NE(dladdr(dlsym(loader, "vkGetInstanceProcAddr"), &info), 0);
    const std::string path = fs::canonical(info.dli_fname).string();
    dlclose(loader);
    if (geteuid() != 0) GTEST_SKIP() << "hiding " << path << " needs root (unshare -m)";
    // A container or chroot may refuse mount namespaces even to root: then skip, saying why.
    const fs::path probeLog = work() / "unshare-probe.log";
    const fs::path probeTarget = work() / "unshare-probe";
    std::ofstream(probeTarget).put('x');
    if (crystals::test::run({"/usr/bin/unshare", "-m", "/bin/sh", "-c",
                             "mount --bind /dev/null \"$0\"", probeTarget.string()},
                            {.cwd = work(), .log = probeLog}) != 0)
        GTEST_SKIP() << "hiding " << path << " needs a private mount namespace, which this "
                     << "system refuses: " << readFile(probeLog);
    const fs::path out = work() / "no-loader.png";
    fs::remove(out);
    const auto r = run({"--headless", "--out", out.string()});  // first, with the loader
    ASSERT_EQ(r.status, 0) << r.output;
    fs::remove(out);
    const fs::path log = work() / "no-loader.log";
    const int status = crystals::test::run(
        {"/usr/bin/unshare", "-m", "/bin/sh", "-c", "mount --bind /dev/null \"$0\" && exec \"$@\"",
         path, CRYSTALS_BIN, "--headless", "--out", out.string()},
        {.cwd = work(), .log = log});
    const std::string output = readFile(log);
    EXPECT_EQ(status, 1) << output;
    EXPECT_CONTAINS(output, "no Vulkan loader found (libvulkan.so.1)");
    EXPECT_CONTAINS(output, "libvulkan1");
    EXPECT_CONTAINS(output, "mesa-vulkan-drivers");
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, UnknownGpuIndexIsNamed) {
    expectExit(run({"--headless", "--gpu", "99", "--out", (work() / "g.png").string()}), 2,
               {"--gpu 99"});
}

TEST_F(Cli, ListGpusShowsLavapipe) {
    expectExit(run({"--list-gpus"}), 0, {"llvmpipe", "cpu", "Vulkan 1."});
}

}  // namespace
