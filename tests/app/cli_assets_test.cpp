// The crystals program's assets on the command line: a missing or corrupt archive, entries
// (meshes, programs, skybox faces down to their PNG chunks' checksums) named when bad, entries
// nothing reads, and --export-assets packed back into the same picture.
#include "cli_fixture.hpp"

namespace {

using namespace cli_tests;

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

TEST_F(Cli, MissingAssetsArchiveNamesIt) {
    expectExit(headless({"--assets", "/nonexistent.res", "--out", (work() / "a.png").string()}), 1,
               {"/nonexistent.res"});
}

TEST_F(Cli, CorruptMeshEntryNamesTheEntry) {
    auto archive = archiveWith("meshes/emerald.obj", "v 1 2 3\nf 1 2 9\n");
    expectExit(headless({"--assets", archive.string(), "--out", (work() / "b.png").string()}), 1,
               {"meshes/emerald.obj"});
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
    expectExit(headless({"--assets", archive.string(), "--out", (work() / "e.png").string()}), 1,
               {"textures/skybox/top.png"});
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

}  // namespace
