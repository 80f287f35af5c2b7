// The crystals program's bad inputs and its contract on the command line: each error names
// the option, file or entry at fault and exits non-zero, before any rendering when it can.
// Each test runs the program in a temporary folder of its own (kept when the test fails).
#include <gtest/gtest.h>

#include <dlfcn.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>

#include "support/image_compare.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using crystals::test::readFile;

namespace {

struct Result {
    int status;
    std::string output;  // stdout and stderr
};

void writeFile(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

class Cli : public testing::Test {
  protected:
    const fs::path& work() const { return dir_.path(); }

    // crystals ARGS, in the test's folder, with `env` changes; each run logs to runN.log.
    Result run(std::vector<std::string> args,
               std::map<std::string, std::optional<std::string>> env = {}) {
        args.insert(args.begin(), CRYSTALS_BIN);
        const fs::path log = work() / ("run" + std::to_string(runs_++) + ".log");
        const int status =
            crystals::test::run(args, {.cwd = work(), .log = log, .env = std::move(env)});
        return {status, readFile(log)};
    }

    static std::vector<std::string> headlessArgs(std::vector<std::string> args) {
        std::vector<std::string> all = {CRYSTALS_BIN, "--headless", "--validate", "--gpu",
                                        "llvmpipe",   "--size",     "64x36"};
        all.insert(all.end(), args.begin(), args.end());
        return all;
    }

    Result headless(std::vector<std::string> args) {
        std::vector<std::string> all = headlessArgs(std::move(args));
        all.erase(all.begin());
        return run(all);
    }

    // An archive holding `entry` with `bytes`, packed by the real resgen.
    fs::path archiveWith(const std::string& entry, const std::string& bytes) const {
        const fs::path root = work() / "archive-src" / fs::path(entry).stem();
        fs::create_directories((root / entry).parent_path());
        writeFile(root / entry, bytes);
        const fs::path out = work() / (fs::path(entry).filename().string() + ".res");
        const fs::path log = work() / "resgen.log";
        EXPECT_EQ(crystals::test::run({RESGEN_BIN, "-o", out.string(), "-C", root.string(), entry},
                                      {.cwd = work(), .log = log}),
                  0)
            << readFile(log);
        return out;
    }

  private:
    crystals::test::TempDir dir_;
    int runs_ = 0;
};

#define EXPECT_CONTAINS(haystack, needle) \
    EXPECT_NE((haystack).find(needle), std::string::npos) << (haystack)

// A whole PNG and nothing else: the signature first, the IEND chunk last.
void expectOnlyAPng(const std::string& bytes) {
    const std::string signature = "\x89PNG\r\n\x1a\n";
    const std::string iend = std::string("IEND\xae\x42\x60\x82", 8);
    ASSERT_GT(bytes.size(), signature.size() + iend.size()) << "got " << bytes.size() << " bytes";
    EXPECT_EQ(bytes.substr(0, signature.size()), signature);
    EXPECT_EQ(bytes.substr(bytes.size() - iend.size()), iend);
}

TEST_F(Cli, UnknownOptionIsAUsageError) {
    auto r = run({"--bogus"});
    EXPECT_EQ(r.status, 2);
    EXPECT_CONTAINS(r.output, "--bogus");
}

// A value out of range of what exists (an effect's name, a device's index or largest size) is
// a usage error, exit 2, as the man page gives it.
TEST_F(Cli, UnknownEffectListsTheValidOnes) {
    auto r = headless({"--effects", "sepia"});
    EXPECT_EQ(r.status, 2);
    EXPECT_CONTAINS(r.output, "sepia");
    EXPECT_CONTAINS(r.output, "invert");
    EXPECT_CONTAINS(r.output, "blur");
}

TEST_F(Cli, ZeroSizeIsAUsageError) {
    auto r = run({"--headless", "--size", "0x0"});
    EXPECT_EQ(r.status, 2);
    EXPECT_CONTAINS(r.output, "--size");
}

TEST_F(Cli, SizeBeyondTheDeviceLimitNamesIt) {
    auto r = headless({"--size", "40000x40000", "--out", (work() / "huge.png").string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_CONTAINS(r.output, "--size 40000x40000");
    EXPECT_CONTAINS(r.output, "up to");
}

TEST_F(Cli, MsaaNotAPowerOfTwoIsAUsageError) {
    auto r = run({"--headless", "--msaa", "3"});
    EXPECT_EQ(r.status, 2);
    EXPECT_CONTAINS(r.output, "--msaa");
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

TEST_F(Cli, UnwritableOutputFailsBeforeRendering) {
    auto r = headless({"-l", "0", "--out", "/nonexistent-folder/x.png"});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "/nonexistent-folder/x.png");
    EXPECT_EQ(r.output.find("device:"), std::string::npos) << "a device was created: " << r.output;
}

// -l N shows level N and the more severe ones: the default 1 (info) shows the device and the
// result, 2 (normal) the result without the details, 3 (warning) neither.
TEST_F(Cli, HigherLogLevelsShowLess) {
    const std::string out = (work() / "levels.png").string();
    const auto one = headless({"--out", out});
    ASSERT_EQ(one.status, 0) << one.output;
    EXPECT_CONTAINS(one.output, "[info] device: ");
    EXPECT_CONTAINS(one.output, "[normal] wrote " + out);
    const auto two = headless({"-l", "2", "--out", out});
    ASSERT_EQ(two.status, 0) << two.output;
    EXPECT_EQ(two.output.find("[info]"), std::string::npos) << two.output;
    EXPECT_CONTAINS(two.output, "[normal] wrote " + out);
    const auto three = headless({"-l", "3", "--out", out});
    ASSERT_EQ(three.status, 0) << three.output;
    EXPECT_EQ(three.output.find("wrote"), std::string::npos) << three.output;
}

TEST_F(Cli, MissingAssetsArchiveNamesIt) {
    auto r = headless({"--assets", "/nonexistent.res", "--out", (work() / "a.png").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "/nonexistent.res");
}

TEST_F(Cli, CorruptMeshEntryNamesTheEntry) {
    auto archive = archiveWith("meshes/emerald.obj", "v 1 2 3\nf 1 2 9\n");
    auto r = headless({"--assets", archive.string(), "--out", (work() / "b.png").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "meshes/emerald.obj");
}

TEST_F(Cli, CrystalMeshWithoutNormalsIsRefused) {
    auto archive = archiveWith("meshes/emerald.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    auto r = headless({"--assets", archive.string(), "--out", (work() / "n.png").string()});
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_CONTAINS(r.output, archive.string() + ":meshes/emerald.obj: line 4: ");
    EXPECT_CONTAINS(r.output, "normals");
    EXPECT_FALSE(fs::exists(work() / "n.png"));
}

// An entry nothing reads was ignored without a word: a folder above the asset names (what
// packing `find` output from outside DIR gives) or a misspelt name.
TEST_F(Cli, AssetsEntryNothingReadsIsNamed) {
    const std::string mesh = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n";
    auto archive = archiveWith("mod/meshes/emerald.obj", mesh);
    auto r = headless({"--assets", archive.string(), "--out", (work() / "m.png").string()});
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_CONTAINS(r.output, "--assets: " + archive.string() +
                                  ": entry \"mod/meshes/emerald.obj\" is no asset the program "
                                  "reads; did you mean meshes/emerald.obj? pack with -C DIR");
    EXPECT_CONTAINS(r.output, "programs/NAME.{vert.spv,frag.spv,reflect}");
    EXPECT_FALSE(fs::exists(work() / "m.png"));
    archive = archiveWith("meshes/emerld.obj", mesh);
    r = headless({"--assets", archive.string(), "--out", (work() / "m.png").string()});
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_CONTAINS(r.output,
                    "entry \"meshes/emerld.obj\" is no asset the program reads. The "
                    "names read: meshes/{emerald,polyhedron,torus_knot,skybox_cube}.obj");
    // The same mesh under its own name is read (and an effect of a new name is an asset).
    archive = archiveWith("meshes/emerald.obj", mesh);
    r = headless({"--assets", archive.string(), "--out", (work() / "m.png").string()});
    EXPECT_EQ(r.status, 0) << r.output;
}

// The mod's starting point: the built-in assets exported, packed again the README's way (find
// prints ./NAME), read back by --assets: the same picture, byte for byte.
TEST_F(Cli, ExportedAssetsPackBackIntoTheSamePicture) {
    const fs::path dir = work() / "mod";
    auto r = run({"--export-assets", dir.string()});
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_CONTAINS(r.output, "exported ");
    for (const char* entry : {"meshes/emerald.obj", "textures/skybox/top.png",
                              "programs/crystal.frag.spv", "sources/post/fullscreen.vert"})
        EXPECT_TRUE(fs::is_regular_file(dir / entry)) << entry;
    const fs::path log = work() / "pack.log";
    ASSERT_EQ(
        crystals::test::run(
            {"/bin/sh", "-c", "\"$0\" -o mod.res -C mod $(cd mod && find . -type f)", RESGEN_BIN},
            {.cwd = work(), .log = log}),
        0)
        << readFile(log);
    r = headless({"--assets", (work() / "mod.res").string(), "--effects", "blur", "--out",
                  (work() / "mod.png").string()});
    ASSERT_EQ(r.status, 0) << r.output;
    r = headless({"--effects", "blur", "--out", (work() / "embedded.png").string()});
    ASSERT_EQ(r.status, 0) << r.output;
    // The same pixels; the files differ only in what drew them (crystals.assets).
    const crystals::test::Image embedded = crystals::test::loadPng(work() / "embedded.png");
    EXPECT_FALSE(embedded.rgba.empty());
    EXPECT_TRUE(crystals::test::loadPng(work() / "mod.png").rgba == embedded.rgba)
        << "the exported assets draw otherwise";
    EXPECT_CONTAINS(readFile(work() / "mod.png"), "crystals.assets");
    EXPECT_CONTAINS(readFile(work() / "mod.png"), "mod.res (fnv1a64 ");
    EXPECT_CONTAINS(readFile(work() / "embedded.png"), "built-in");

    // Again into the same folder: refused before anything is written.
    const auto before = fs::last_write_time(dir / "meshes/emerald.obj");
    r = run({"--export-assets", dir.string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "--export-assets: " + dir.string() + ": the folder is not empty");
    EXPECT_EQ(fs::last_write_time(dir / "meshes/emerald.obj"), before);
    r = run({"--export-assets", (work() / "mod.res").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "not a folder");
    r = run({"--export-assets", (work() / "other").string(), "--headless"});
    EXPECT_EQ(r.status, 2);
    EXPECT_CONTAINS(r.output, "--export-assets");
    EXPECT_CONTAINS(r.output, "--headless");
    EXPECT_FALSE(fs::exists(work() / "other"));
}

TEST_F(Cli, CorruptProgramEntriesNameTheEntry) {
    auto spirv = archiveWith("programs/crystal.vert.spv", "not spir-v at all, clearly");
    auto r = headless({"--assets", spirv.string(), "--out", (work() / "c.png").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "programs/crystal.vert.spv");

    auto reflect = archiveWith("programs/skybox.reflect", "crystals-reflection 1\nnonsense\n");
    r = headless({"--assets", reflect.string(), "--out", (work() / "d.png").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "programs/skybox.reflect");
}

TEST_F(Cli, CorruptSkyboxFaceNamesTheEntry) {
    auto archive = archiveWith("textures/skybox/top.png", "\x89PNG but not really");
    auto r = headless({"--assets", archive.string(), "--out", (work() / "e.png").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "textures/skybox/top.png");
}

TEST_F(Cli, NoDriverSaysWhichPackageProvidesOne) {
    const fs::path icd = work() / "no-driver.json";
    writeFile(icd, "{}");
    auto r = run({"--headless", "--out", (work() / "f.png").string()},
                 {{"VK_ICD_FILENAMES", icd.string()}, {"VK_DRIVER_FILES", icd.string()}});
    EXPECT_EQ(r.status, 1);
    EXPECT_CONTAINS(r.output, "mesa-vulkan-drivers");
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

// The window's own options do nothing off screen, and the run says so (scripts/run passes the
// same options to its headless fallback, so they are not an error).
TEST_F(Cli, WindowOptionsOffScreenAreNamedAsIgnored) {
    const fs::path out = work() / "window-options.png";
    const auto r = headless({"-f", "--vsync", "off", "--present", "x11", "--out", out.string()});
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_CONTAINS(r.output,
                    "[warning] -f, --vsync, --present: for the window; ignored off screen");
    EXPECT_TRUE(fs::exists(out));
    EXPECT_EQ(headless({"--out", out.string()}).output.find("[warning]"), std::string::npos);
}

TEST_F(Cli, UnknownGpuIndexIsNamed) {
    auto r = run({"--headless", "--gpu", "99", "--out", (work() / "g.png").string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_CONTAINS(r.output, "--gpu 99");
}

TEST_F(Cli, ListGpusShowsLavapipe) {
    auto r = run({"--list-gpus"});
    EXPECT_EQ(r.status, 0);
    EXPECT_CONTAINS(r.output, "llvmpipe");
    EXPECT_CONTAINS(r.output, "cpu");
    EXPECT_CONTAINS(r.output, "Vulkan 1.");
}

TEST_F(Cli, PatternWritesEveryFrameQuietlyWhenNotATerminal) {
    const fs::path dir = work() / "seq";
    fs::create_directories(dir);
    auto r = headless({"--frames", "3", "--out", (dir / "frame-%02d.png").string()});
    EXPECT_EQ(r.status, 0) << r.output;
    for (const char* name : {"frame-00.png", "frame-01.png", "frame-02.png"})
        EXPECT_TRUE(fs::exists(dir / name)) << name;
    EXPECT_FALSE(fs::exists(dir / "frame-03.png"));
    EXPECT_EQ(r.output.find("frames/s"), std::string::npos) << "progress shown off a terminal";
}

// On a terminal (script(1) gives the run one): the progress line is ended before the closing
// "wrote ..." line, which starts a line of its own, and the progress is not printed again.
TEST_F(Cli, ProgressOnATerminalEndsBeforeTheClosingLine) {
    const fs::path dir = work() / "tty";
    fs::create_directories(dir);
    std::string command;
    for (const std::string& a :
         headlessArgs({"--frames", "3", "--out", (dir / "frame-%02d.png").string()}))
        command += "'" + a + "' ";
    const fs::path typescript = work() / "typescript", log = work() / "script.log";
    const int status = crystals::test::run(
        {"/usr/bin/script", "-qfec", command, typescript.string()}, {.cwd = work(), .log = log});
    ASSERT_EQ(status, 0) << readFile(log);
    const std::string text = readFile(typescript);
    EXPECT_CONTAINS(text, "frame 3/3");  // the progress was shown
    const size_t wrote = text.find("] wrote 3 frames");
    ASSERT_NE(wrote, std::string::npos) << text;
    const size_t lineStart = text.rfind('\n', wrote);
    ASSERT_NE(lineStart, std::string::npos) << text;
    EXPECT_EQ(text.substr(lineStart, wrote - lineStart).find("frames/s"), std::string::npos)
        << "the closing line is glued onto the progress line:\n"
        << text;
    EXPECT_EQ(text.find("frames/s", wrote), std::string::npos)
        << "the progress line is printed after the closing line:\n"
        << text;
}

// A flat JSON object's members, each value as written (strings unquoted, without escapes);
// empty when `text` is not one object of string, number, true, false or null members.
std::map<std::string, std::string> flatJson(const std::string& text) {
    std::map<std::string, std::string> members;
    size_t i = 0;
    const auto skip = [&] {
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    };
    const auto string = [&](std::string& out) {
        if (i >= text.size() || text[i] != '"') return false;
        const size_t end = text.find('"', i + 1);
        if (end == std::string::npos) return false;
        out = text.substr(i + 1, end - i - 1);
        i = end + 1;
        return true;
    };
    skip();
    if (i >= text.size() || text[i++] != '{') return {};
    for (;;) {
        skip();
        std::string key, value;
        if (!string(key)) return {};
        skip();
        if (i >= text.size() || text[i++] != ':') return {};
        skip();
        if (!string(value)) {
            const size_t end = text.find_first_of(",}", i);
            if (end == std::string::npos) return {};
            value = text.substr(i, end - i);
            while (!value.empty() && std::isspace(static_cast<unsigned char>(value.back())))
                value.pop_back();
            const bool word = value == "true" || value == "false" || value == "null";
            char* stop = nullptr;
            std::strtod(value.c_str(), &stop);
            if (!word && (value.empty() || *stop != '\0')) return {};
            i = end;
        }
        if (!members.emplace(key, value).second) return {};
        skip();
        if (i < text.size() && text[i] == ',') {
            ++i;
            continue;
        }
        if (i >= text.size() || text[i++] != '}') return {};
        skip();
        return i == text.size() ? members : std::map<std::string, std::string>{};
    }
}

TEST_F(Cli, BenchmarkPrintsOneJsonObject) {
    const auto r = crystals::test::capture(
        {CRYSTALS_BIN, "--benchmark", "--gpu", "llvmpipe", "--frames", "5", "--size", "64x36",
         "--effects", "blur", "--msaa", "2", "--overlay", "--turn", "4:-2", "-l", "3"},
        {.cwd = work()});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto json = flatJson(r.out);
    ASSERT_FALSE(json.empty()) << "not one flat JSON object: " << r.out;
    EXPECT_EQ(json.at("frames"), "5");
    for (const char* key : {"mean_ms", "median_ms", "p95_ms", "p99_ms", "fps"})
        EXPECT_GT(std::strtod(json.at(key).c_str(), nullptr), 0.0) << key << " in " << r.out;
    EXPECT_GT(std::strtod(json.at("first_frame_ms").c_str(), nullptr), 0.0) << r.out;
    EXPECT_EQ(json.at("width"), "64");
    EXPECT_EQ(json.at("height"), "36");
    EXPECT_EQ(json.at("effects"), "blur");
    EXPECT_EQ(json.at("msaa"), "4");  // lavapipe offers 1 and 4: 2 rounds up
    EXPECT_EQ(json.at("msaa_requested"), "2");
    EXPECT_EQ(json.at("overlay"), "true");
    EXPECT_EQ(json.at("turn"), "4:-2");
    EXPECT_EQ(json.at("present"), "null");  // off screen
    EXPECT_NE(json.at("device").find("llvmpipe"), std::string::npos) << r.out;
    const auto version = crystals::test::capture({CRYSTALS_BIN, "--version"}, {.cwd = work()});
    EXPECT_EQ(version.out, "crystals " + json.at("version") + "\n");
}

// Without --frames, enough frames for the percentiles to mean something: never one frame and
// a zero mean.
TEST_F(Cli, BenchmarkDefaultsToManyFrames) {
    const auto r = crystals::test::capture(
        {CRYSTALS_BIN, "--benchmark", "--gpu", "llvmpipe", "--size", "16x16", "-l", "3"},
        {.cwd = work()});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto json = flatJson(r.out);
    ASSERT_FALSE(json.empty()) << r.out;
    EXPECT_EQ(json.at("frames"), "300");
    EXPECT_GT(std::strtod(json.at("mean_ms").c_str(), nullptr), 0.0) << r.out;
}

TEST_F(Cli, WithoutDisplayTheWindowSaysSoAndHowToRenderHeadless) {
    auto r = run({}, {{"DISPLAY", std::nullopt}, {"WAYLAND_DISPLAY", std::nullopt}});
    EXPECT_EQ(r.status, 4);
    EXPECT_CONTAINS(r.output, "no display");
    EXPECT_CONTAINS(r.output, "--headless");
}

}  // namespace

TEST_F(Cli, OutDashWritesOnePngToStandardOutputAndLogsElsewhere) {
    const auto r = crystals::test::capture(headlessArgs({"--out", "-"}), {.cwd = work()});
    EXPECT_EQ(r.status, 0) << r.err;
    expectOnlyAPng(r.out);
    EXPECT_FALSE(fs::exists(work() / "-"));
}

TEST_F(Cli, OutNamingOurStandardOutputWritesThroughIt) {
    // /dev/stdout (a link to /proc/self/fd/1) goes the same way; that name is not tried here
    // because the old behaviour renamed a file over /dev/stdout itself.
    const auto r =
        crystals::test::capture(headlessArgs({"--out", "/proc/self/fd/1"}), {.cwd = work()});
    EXPECT_EQ(r.status, 0) << r.err;
    expectOnlyAPng(r.out);
}

TEST_F(Cli, PatternOnStandardOutputIsAUsageError) {
    for (const char* out : {"-%d.png", "/dev/fd/%d"}) {
        const auto r = headless({"--out", out});
        EXPECT_EQ(r.status, 2) << out;
        EXPECT_CONTAINS(r.output, "--out");
        EXPECT_CONTAINS(r.output, out);
    }
}

// A name whose extension is not one crystals writes, a pattern for a video and --out with
// --benchmark are usage errors naming --out, what was given and what it takes; nothing is
// written. Extensions match in any case.
TEST_F(Cli, OutNamesWhatItWrites) {
    for (const char* out : {"x.avi", "x.jpg", "x", "v-%03d.mp4"}) {
        const auto r = headless({"--out", out});
        EXPECT_EQ(r.status, 2) << out << "\n" << r.output;
        EXPECT_CONTAINS(r.output, std::string("--out: expected a "));
        EXPECT_CONTAINS(r.output, std::string("got \"") + out + "\"");
        EXPECT_CONTAINS(r.output, "ending in .png");
    }
    EXPECT_CONTAINS(headless({"--out", "x.avi"}).output, ".png (one PNG), .mp4, .webm or .gif");
    const auto bench =
        run({"--benchmark", "--gpu", "llvmpipe", "--size", "64x36", "--out", "b.png"});
    EXPECT_EQ(bench.status, 2) << bench.output;
    EXPECT_CONTAINS(bench.output, "--out b.png: --benchmark takes no --out");
    for (const char* name : {"x.avi", "x.jpg", "x", "v-%03d.mp4", "v-000.mp4", "b.png"})
        EXPECT_FALSE(fs::exists(work() / name)) << name;
    const auto upper = headless({"--out", "SHOT.PNG"});
    ASSERT_EQ(upper.status, 0) << upper.output;
    expectOnlyAPng(readFile(work() / "SHOT.PNG"));
}

TEST_F(Cli, OutFifoIsWrittenInPlaceForItsReader) {
    const fs::path fifo = work() / "frames.fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
    // Opened for reading first, without waiting, so that the writer's open never blocks.
    const int fd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    ASSERT_GE(fd, 0) << std::strerror(errno);
    std::vector<std::string> args = headlessArgs({"--out", fifo.string()});
    const pid_t pid = crystals::test::spawn(args, {.cwd = work(), .log = work() / "fifo.log"});
    std::string got;
    std::optional<int> status;
    auto drain = [&] {
        char buffer[65536];
        for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) got.append(buffer, n);
    };
    // Until it exits, at most 300 s; poll returns at once (POLLHUP) while no writer has it open.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
    while (!status && std::chrono::steady_clock::now() < deadline) {
        pollfd p{fd, POLLIN, 0};
        ::poll(&p, 1, 50);
        drain();
        status = crystals::test::waitFor(pid, 0.01);
    }
    if (!status) crystals::test::kill(pid);
    drain();
    ::close(fd);
    ASSERT_TRUE(status) << "crystals did not finish";
    EXPECT_EQ(*status, 0) << readFile(work() / "fifo.log");
    struct stat st {};
    ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO was replaced";
    expectOnlyAPng(got);
}

TEST_F(Cli, OutCharacterDeviceIsWrittenInPlace) {
    const fs::path device = work() / "null";
    if (::mknod(device.c_str(), S_IFCHR | 0666, ::makedev(1, 3)) != 0)
        GTEST_SKIP() << "mknod of a character device (1,3) refused: " << std::strerror(errno)
                     << " (needs root with CAP_MKNOD)";
    const auto r = headless({"--out", device.string()});
    EXPECT_EQ(r.status, 0) << r.output;
    struct stat st {};
    ASSERT_EQ(::lstat(device.c_str(), &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the device node was replaced by a file";
}

// The one file policy (docs/architecture.md#file-outputs), as resgen -o: a link is kept and its
// target replaced, the temporary beside the target; a link to nothing is refused before
// rendering, nothing created.
TEST_F(Cli, OutLinkIsKeptAndItsTargetReplaced) {
    fs::create_directories(work() / "renders");
    writeFile(work() / "renders" / "shot.png", "old");
    fs::create_symlink("renders/shot.png", work() / "link.png");
    auto r = headless({"--out", "link.png"});
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::is_symlink(work() / "link.png")) << "the link was replaced by a file";
    expectOnlyAPng(readFile(work() / "renders" / "shot.png"));
    EXPECT_EQ(std::distance(fs::directory_iterator(work() / "renders"), fs::directory_iterator()),
              1)
        << "a temporary is left beside the target";

    fs::create_symlink("renders/missing.png", work() / "dangling.png");
    r = headless({"-l", "0", "--out", "dangling.png"});
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_CONTAINS(r.output, "cannot write \"dangling.png\": a symbolic link to a missing file");
    EXPECT_EQ(r.output.find("device:"), std::string::npos) << "rendered first: " << r.output;
    EXPECT_TRUE(fs::is_symlink(work() / "dangling.png"));
    EXPECT_FALSE(fs::exists(work() / "renders" / "missing.png"));
}

TEST_F(Cli, CameraStraightDownRendersAPicture) {
    const fs::path out = work() / "down.png";
    const auto r = headless({"--camera", "0,3,0:0,-1,0", "--out", out.string()});
    ASSERT_EQ(r.status, 0) << r.output;
    const crystals::test::Image image = crystals::test::loadPng(out);
    int lit = 0;
    for (size_t i = 0; i < image.rgba.size(); i += 4)
        if (image.rgba[i] + image.rgba[i + 1] + image.rgba[i + 2] > 30) ++lit;
    EXPECT_GT(lit, static_cast<int>(image.width * image.height / 10)) << "black";
}

TEST_F(Cli, CameraDirectionTooShortToNormaliseIsAUsageError) {
    const auto r = headless({"--camera", "0,0,5:1e-30,0,0", "--out", (work() / "t.png").string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_CONTAINS(r.output, "--camera");
    EXPECT_CONTAINS(r.output, "1e-30,0,0");
}

// A 1024x1024 RGB PNG (the embedded faces' size), its pixels in stored (level 0) deflate
// blocks so that flipping one of them keeps the stream decodable: only the checksums tell.
struct PngParts {
    std::string ihdr, idat;  // chunk data
};

PngParts facePng() {
    const uint32_t side = 1024;
    std::string raw;
    for (uint32_t y = 0; y < side; ++y) {
        raw += '\0';  // filter: none
        for (uint32_t x = 0; x < side; ++x) raw += {char(x), char(y), char(x ^ y)};
    }
    std::string z(compressBound(raw.size()), '\0');
    uLongf size = z.size();
    EXPECT_EQ(compress2(reinterpret_cast<Bytef*>(z.data()), &size,
                        reinterpret_cast<const Bytef*>(raw.data()), raw.size(), 0),
              Z_OK);
    z.resize(size);
    const std::string ihdr = {0, 0, 4, 0, 0, 0, 4, 0, 8, 2, 0, 0, 0};
    return {ihdr, z};
}

std::string bigEndian(uint32_t v) {
    return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}

// A chunk of `type` and `data`, its CRC that of `crcData` (the same data unless a test breaks it).
std::string chunk(const std::string& type, const std::string& data, const std::string& crcData) {
    const std::string typed = type + crcData;
    const uLong crc =
        crc32(0, reinterpret_cast<const Bytef*>(typed.data()), static_cast<uInt>(typed.size()));
    return bigEndian(static_cast<uint32_t>(data.size())) + type + data +
           bigEndian(static_cast<uint32_t>(crc));
}

std::string png(const PngParts& parts, const std::string& idatForCrc) {
    return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", parts.ihdr, parts.ihdr) +
           chunk("IDAT", parts.idat, idatForCrc) + chunk("IEND", "", "");
}

TEST_F(Cli, SkyboxFaceWithABadChunkCrcNamesTheEntry) {
    PngParts parts = facePng();
    const std::string good = parts.idat;
    parts.idat[parts.idat.size() / 2] ^= 0x10;  // a pixel byte; the CRC is that of the original
    auto archive = archiveWith("textures/skybox/top.png", png(parts, good));
    auto r = headless({"--assets", archive.string(), "--out", (work() / "crc.png").string()});
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_CONTAINS(r.output, "textures/skybox/top.png");
}

TEST_F(Cli, SkyboxFaceWithABadAdler32NamesTheEntry) {
    PngParts parts = facePng();
    parts.idat[parts.idat.size() / 2] ^= 0x10;  // a pixel byte, the CRC fixed up: only the
                                                // zlib stream's Adler-32 is wrong now
    auto archive = archiveWith("textures/skybox/left.png", png(parts, parts.idat));
    auto r = headless({"--assets", archive.string(), "--out", (work() / "adler.png").string()});
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_CONTAINS(r.output, "textures/skybox/left.png");
}

TEST_F(Cli, SkyboxFaceWellFormedIsAccepted) {
    const PngParts parts = facePng();  // the test's own PNG writer, checked once
    auto archive = archiveWith("textures/skybox/top.png", png(parts, parts.idat));
    auto r = headless({"--assets", archive.string(), "--out", (work() / "ok.png").string()});
    EXPECT_EQ(r.status, 0) << r.output;
}
