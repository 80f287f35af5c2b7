// --assets archives whose entries parse but are absurd are refused before anything is decoded
// or drawn, naming the archive and the entry: skybox faces that are not square, not of one
// size or beyond the pixel budget (checked from their PNG headers), an OBJ with a face past its
// vertices; and an archive truncated while crystals runs does not crash it (it was mapped; it
// is now read into memory).
#include <gtest/gtest.h>

#include <fstream>

#include "effects_support.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using namespace crystals::test;

namespace {

void put32be(std::string& s, uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) s.push_back(static_cast<char>(v >> shift));
}

// The PNG chunk CRC (CRC-32, polynomial 0xedb88320) of `bytes`.
uint32_t crc32(const std::string& bytes) {
    uint32_t crc = 0xffffffffu;
    for (const char c : bytes) {
        crc ^= static_cast<uint8_t>(c);
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

// A PNG signature and a well-formed IHDR of `width` x `height` RGBA8, then IEND: enough for a
// header check, which must refuse it before any pixel data is looked for.
std::string pngHeader(uint32_t width, uint32_t height) {
    std::string out = "\x89PNG\r\n\x1a\n";
    auto chunk = [&](const std::string& type, const std::string& data) {
        put32be(out, static_cast<uint32_t>(data.size()));
        out += type + data;
        put32be(out, crc32(type + data));
    };
    std::string ihdr;
    put32be(ihdr, width);
    put32be(ihdr, height);
    ihdr +=
        std::string("\x08\x06\x00\x00\x00", 5);  // 8 bits, RGBA, deflate, filter 0, no interlace
    chunk("IHDR", ihdr);
    chunk("IEND", "");
    return out;
}

class AssetLimits : public EffectsTest {
  protected:
    // An archive of `entries` (name -> bytes), packed by resgen.
    fs::path pack(const std::vector<std::pair<std::string, std::string>>& entries) const {
        const fs::path dir = workDir() / "tree";
        std::vector<std::string> args{RESGEN_BIN, "-o", (workDir() / "override.res").string(), "-C",
                                      dir.string()};
        for (const auto& [name, bytes] : entries) {
            fs::create_directories((dir / name).parent_path());
            std::ofstream(dir / name, std::ios::binary) << bytes;
            args.push_back(name);
        }
        const fs::path log = workDir() / "pack.log";
        EXPECT_EQ(run(args, {.cwd = workDir(), .log = log}), 0) << readFile(log);
        return workDir() / "override.res";
    }
    // An archive of `name` holding `bytes` is refused, the message naming the archive's path
    // and the entry: "ARCHIVE:NAME: what".
    void expectEntryRefused(const std::string& name, const std::string& bytes,
                            const std::string& what) const {
        const fs::path archive = pack({{name, bytes}});
        EXPECT_CONTAINS(refused(archive), archive.string() + ":" + name + ": " + what);
    }
    std::string refused(const fs::path& archive) const {
        const RunResult r = runCrystals("refused", {"--assets", archive.string()});
        EXPECT_EQ(r.status, 1) << r.log;
        EXPECT_FALSE(fs::exists(workDir() / "refused.png"));
        return r.log;
    }
};

TEST_F(AssetLimits, SkyboxFaceThatIsNotSquareIsRefused) {
    expectEntryRefused("textures/skybox/top.png", pngHeader(64, 32),
                       "skybox face of 64x32 is not square; expected six square faces of one size");
}

TEST_F(AssetLimits, SkyboxFaceOfAnotherSizeIsRefused) {
    expectEntryRefused("textures/skybox/back.png", pngHeader(512, 512),
                       "skybox face of 512x512 is not of the size of textures/skybox/right.png");
}

TEST_F(AssetLimits, SkyboxFaceBeyondThePixelBudgetIsRefused) {
    expectEntryRefused("textures/skybox/right.png", pngHeader(16000, 16000),
                       "skybox face of 16000x16000 is beyond the limit of 4096x4096");
}

TEST_F(AssetLimits, MeshWithAFacePastItsVerticesIsRefused) {
    expectEntryRefused("meshes/emerald.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
                       "line 4: face refers to position 4, but 3 are defined so far");
}

// Truncated to nothing after the first frame is out: the run goes on and ends normally (the
// SIGBUS of a mapping is shown by res_reader_test's ReadArchiveSurvivesItsFileTruncated).
TEST_F(AssetLimits, ArchiveTruncatedWhileRunningDoesNotCrash) {
    const fs::path archive =
        pack({{"meshes/emerald.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n"}});
    const pid_t pid =
        spawn({CRYSTALS_BIN, "--headless", "--gpu", "llvmpipe", "--size", "32x32", "--frames",
               "120", "--assets", archive.string(), "--out", (workDir() / "f%03d.png").string()},
              {.cwd = workDir(), .log = workDir() / "run.log"});
    for (int i = 0; i < 600 && !fs::exists(workDir() / "f001.png"); ++i) waitFor(pid, 0.05);
    fs::resize_file(archive, 0);
    const std::optional<int> status = waitFor(pid, 120);
    if (!status) kill(pid);
    EXPECT_EQ(status, 0) << readFile(workDir() / "run.log");
    EXPECT_TRUE(fs::exists(workDir() / "f119.png"));
}

}  // namespace
