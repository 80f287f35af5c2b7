// What resgen refuses to read or write: unsafe names (before unpacking anything), names unpack
// would refuse, inputs that are not regular files, reading commands on what is not an archive.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <array>
#include <cstring>

#include "golden.hpp"
#include "res/archive.hpp"
#include "source_tree.hpp"
#include "tool_support.hpp"

namespace {

using namespace resgentest;

TEST_F(Fixture, UnpackRefusesUnsafeNamesBeforeWriting) {
    for (const char* bad : {"/etc/evil", "x/../../evil", "..", "ok/.."}) {
        // "a-first" sorts first: it must not be written either.
        std::vector<std::byte> b = restest::hexBytes({0x52, 0x45, 0x53, 0x01, 0, 0, 0, 2});
        auto entry = [&](const std::string& name, std::uint32_t offset) {
            for (int i = 0; i < 4; ++i) b.push_back(std::byte(name.size() >> (24 - 8 * i)));
            for (char c : name) b.push_back(std::byte(c));
            for (int i = 0; i < 4; ++i) b.push_back(std::byte{0});
            for (int i = 0; i < 4; ++i) b.push_back(std::byte(offset >> (24 - 8 * i)));
        };
        const auto tableEnd = static_cast<std::uint32_t>(8 + 12 + 7 + 12 + std::strlen(bad));
        entry("a-first", tableEnd);
        entry(bad, tableEnd);
        writeFile(dir / "bad.res", b);
        const auto out = dir / "out";
        std::filesystem::remove_all(out);
        std::filesystem::create_directories(out);
        const auto r = run({resgen, "unpack", (dir / "bad.res").string(), "-C", out.string()});
        EXPECT_EQ(r.exitCode, 1) << bad;
        EXPECT_TRUE(contains(r.err, "bad.res: entry 1, byte 31: refusing to unpack")) << r.err;
        EXPECT_TRUE(std::filesystem::is_empty(out)) << bad;
    }
}

// One rule for names, that of unpack (res/entry_name.hpp), checked when packing: a FILE that
// would name an absolute entry or one with ".." is a usage error (exit 2) naming the -C form,
// nothing written; and so is, as a data error (exit 1), such a name in an archive merged.
TEST_F(Fixture, PackingRefusesNamesUnpackRefuses) {
    const std::string abs = (dir / "in/a.txt").string();
    for (const auto& [file, why, hint] : std::vector<std::array<std::string, 3>>{
             {"../a.txt", "a name with a \"..\" component", "resgen -C DIR FILE..."},
             {"in/../in/a.txt", "a name with a \"..\" component", "resgen -C DIR FILE..."},
             {abs, "an absolute name", "resgen -C " + (dir / "in").string() + " a.txt"}}) {
        const auto r = run({resgen, "-o", "up.res", file}, dir / "in");
        EXPECT_EQ(r.exitCode, 2) << file;
        EXPECT_TRUE(contains(r.err, file + ": it would be the entry \"" + file + "\", " + why +
                                        ", which resgen unpack refuses"))
            << r.err;
        EXPECT_TRUE(contains(r.err, "(" + hint + ")")) << r.err;
        EXPECT_FALSE(std::filesystem::exists(dir / "in/up.res")) << file;
    }
    // The archive's own entry table, as unpack's test writes it: one entry named "../evil".
    std::vector<std::byte> b = restest::hexBytes({0x52, 0x45, 0x53, 0x01, 0, 0, 0, 1});
    const std::string bad = "../evil";
    for (int i = 0; i < 4; ++i) b.push_back(std::byte(bad.size() >> (24 - 8 * i)));
    for (char c : bad) b.push_back(std::byte(c));
    for (int i = 0; i < 4; ++i) b.push_back(std::byte{0});                         // size 0
    for (const int byte : {0, 0, 0, 8 + 4 + 7 + 8}) b.push_back(std::byte(byte));  // at the end
    writeFile(dir / "bad.res", b);
    const auto merged = run({resgen, "-o", "m.res", "bad.res"}, dir.path());
    EXPECT_EQ(merged.exitCode, 1);
    EXPECT_TRUE(contains(merged.err,
                         "the entry name \"../evil\" is a name with a \"..\" "
                         "component, which no archive holds"))
        << merged.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "m.res"));
}

// Inputs that are not regular files are refused at once, naming their kind: a FIFO without a
// writer used to block `resgen list` forever.
TEST_F(Fixture, InputsThatAreNotRegularFilesAreRefused) {
    ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
    const std::string fifo = (dir / "fifo").string();
    for (const auto& args : std::vector<std::vector<std::string>>{
             {resgen, "list", fifo},
             {resgen, "verify", fifo},
             {resgen, "-o", "x.res", "-C", dir.path().string(), "fifo"},
             {resgen, "bake", "--name", "x", "--frag", fifo, "-o", "x.res"}}) {
        const auto r = run(args, dir.path());
        EXPECT_EQ(r.exitCode, 1) << args[1];
        EXPECT_TRUE(contains(r.err, fifo + ": not a regular file (a FIFO)")) << r.err;
    }
    const auto zero = run({resgen, "-o", "x.res", "-C", "/dev", "zero"}, dir.path());
    EXPECT_EQ(zero.exitCode, 1);
    EXPECT_TRUE(contains(zero.err, "/dev/zero: not a regular file (a character device)"))
        << zero.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.res"));
}

// list, extract, unpack and verify read the table into memory and the data through the
// descriptor (no mapping to fault): what is not a regular file, and a table beyond the limit,
// are refused with a message naming the file.
TEST_F(Fixture, ReadingCommandsRefuseWhatIsNotAnArchiveFile) {
    ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
    // One entry whose name takes 17 MiB: its table is beyond the 16 MiB limit.
    std::string huge = std::string("RES\x01", 4) + std::string("\0\0\0\x01", 4);
    const std::uint32_t nameLength = 17u << 20;
    for (int shift = 24; shift >= 0; shift -= 8) huge += char((nameLength >> shift) & 0xff);
    huge += std::string(nameLength, 'n') + std::string(8, '\0');
    writeFile(dir / "huge.res", huge);
    const std::vector<std::pair<std::string, std::string>> cases = {
        {(dir / "fifo").string(), ": not a regular file (a FIFO)"},
        {(dir / "in").string(), ": not a regular file (a directory)"},
        {"/dev/zero", ": not a regular file (a character device)"},
        {(dir / "huge.res").string(),
         ": the entry table takes more than 16777216 bytes, beyond the limit"}};
    for (const auto& [file, why] : cases) {
        for (const std::vector<std::string>& args :
             {std::vector<std::string>{resgen, "list", file},
              {resgen, "verify", file},
              {resgen, "extract", file, "a"},
              {resgen, "unpack", file, "-C", (dir / "o").string()}}) {
            const auto r = run(args, dir.path());
            EXPECT_EQ(r.exitCode, 1) << args[1] << " " << file;
            EXPECT_TRUE(contains(r.err, file + why)) << args[1] << ": " << r.err;
        }
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "o"));
}

}  // namespace
