// The resgen tool, run as a separate process: packing, -C, merging, list, extract, resread,
// unpack, verify, --help, exit codes (1 data, 2 usage), messages and atomic output.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <array>
#include <cstring>

#include "golden.hpp"
#include "res/archive.hpp"
#include "tool_support.hpp"

namespace {

using namespace resgentest;
const std::string resread = RESREAD_EXE;

// A source tree: in/a.txt, in/sub/b.bin, in/empty.
struct Fixture : ::testing::Test {
    TempDir dir;
    void SetUp() override {
        writeFile(dir / "in/a.txt", "alpha\n");
        writeFile(dir / "in/sub/b.bin", restest::randomBytes(200'000, 9));
        writeFile(dir / "in/empty", std::string_view{});
    }
    restest::RunResult pack(std::vector<std::string> args) {
        args.insert(args.begin(), resgen);
        return run(args, dir.path());
    }
};

TEST_F(Fixture, PacksToStdoutAndOutTheSame) {
    // The 2014 usage: resgen FILE... > out.res
    const auto r = run({"/bin/sh", "-c", resgen + " in/a.txt in/sub/b.bin > std.res"}, dir.path());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_EQ(pack({"-o", "o.res", "in/a.txt", "in/sub/b.bin"}).exitCode, 0);
    EXPECT_EQ(readFile(dir / "std.res"), readFile(dir / "o.res"));
    const auto a = res::Archive::open(dir / "o.res");
    ASSERT_EQ(a.entries().size(), 2u);
    EXPECT_EQ(a.entries()[0].name, "in/a.txt");  // named by the argument
}

TEST_F(Fixture, DashCNamesRelativeToTheFolder) {
    const auto r = pack({"-o", "c.res", "-C", "in", "a.txt", "sub/b.bin", "empty"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto a = res::Archive::open(dir / "c.res");
    ASSERT_EQ(a.entries().size(), 3u);
    EXPECT_EQ(a.entries()[0].name, "a.txt");
    EXPECT_EQ(a.entries()[1].name, "empty");
    EXPECT_EQ(a.entries()[2].name, "sub/b.bin");
    const auto b = readFile(dir / "in/sub/b.bin");
    EXPECT_TRUE(std::equal(b.begin(), b.end(), a.find("sub/b.bin")->data.begin(),
                           a.find("sub/b.bin")->data.end()));
    // -C applies to the FILEs after it only; an absolute FILE after -C is a usage error.
    EXPECT_EQ(pack({"-o", "d.res", "in/a.txt", "-C", "in/sub", "b.bin"}).exitCode, 0);
    const auto d = res::Archive::open(dir / "d.res");
    EXPECT_NE(d.find("in/a.txt"), nullptr);
    EXPECT_NE(d.find("b.bin"), nullptr);
    const auto abs = pack({"-o", "e.res", "-C", "in", (dir / "in/a.txt").string()});
    EXPECT_EQ(abs.exitCode, 2);
    EXPECT_TRUE(contains(abs.err, "absolute")) << abs.err;
}

TEST_F(Fixture, Deterministic) {
    ASSERT_EQ(pack({"-o", "1.res", "-C", "in", "a.txt", "sub/b.bin"}).exitCode, 0);
    std::filesystem::last_write_time(
        dir / "in/a.txt", std::filesystem::file_time_type::clock::now() - std::chrono::hours(100));
    ASSERT_EQ(pack({"-o", "2.res", "-C", "in", "sub/b.bin", "a.txt"}).exitCode, 0);
    EXPECT_EQ(readFile(dir / "1.res"), readFile(dir / "2.res"));
}

TEST_F(Fixture, MergesArchivesAndRefusesDuplicates) {
    writeFile(dir / "old.res", restest::golden2014());
    ASSERT_EQ(pack({"-o", "part.res", "-C", "in", "a.txt"}).exitCode, 0);
    const auto r = pack({"-o", "m.res", "old.res", "part.res", "-C", "in", "empty"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto a = res::Archive::open(dir / "m.res");
    ASSERT_EQ(a.entries().size(), 5u);  // a, a.txt, b/c, empty, z
    EXPECT_NE(a.find("b/c"), nullptr);
    EXPECT_NE(a.find("a.txt"), nullptr);

    const auto dup = pack({"-o", "m.res", "part.res", "-C", "in", "a.txt"});
    EXPECT_EQ(dup.exitCode, 1);
    EXPECT_TRUE(contains(dup.err, "duplicate entry name \"a.txt\"")) << dup.err;
    EXPECT_TRUE(contains(dup.err, "part.res (entry 1)")) << dup.err;
    EXPECT_TRUE(contains(dup.err, "in/a.txt")) << dup.err;
    EXPECT_EQ(pack({"--replace", "-o", "r.res", "part.res", "-C", "in", "a.txt"}).exitCode, 0);
}

TEST_F(Fixture, ListShowsUserEntries) {
    ASSERT_EQ(pack({"-o", "c.res", "-C", "in", "a.txt", "empty"}).exitCode, 0);
    const auto r = run({resgen, "list", (dir / "c.res").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, "a.txt\t6\t80\nempty\t0\t96\n");  // no .res-checksums line
    writeFile(dir / "old.res", restest::golden2014());
    EXPECT_EQ(run({resgen, "list", (dir / "old.res").string()}).out,
              "a\t2\t64\nb/c\t0\t66\nz\t3\t66\n");
}

TEST_F(Fixture, ExtractAndResread) {
    ASSERT_EQ(pack({"-o", "c.res", "-C", "in", "a.txt", "sub/b.bin"}).exitCode, 0);
    const std::string archive = (dir / "c.res").string();
    auto r = run({resgen, "extract", archive, "a.txt"});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.out, "alpha\n");
    r = run({resgen, "extract", archive, "sub/b.bin", "-o", (dir / "b.out").string()});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readFile(dir / "b.out"), readFile(dir / "in/sub/b.bin"));
    r = run({resread, archive, "a.txt"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, "alpha\n");
    r = run({resgen, "extract", archive, "nope"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "no entry named \"nope\"")) << r.err;
    EXPECT_EQ(run({resread, archive}).exitCode, 2);
}

TEST_F(Fixture, UnpackWritesEveryEntry) {
    ASSERT_EQ(pack({"-o", "c.res", "-C", "in", "a.txt", "sub/b.bin", "empty"}).exitCode, 0);
    const auto r = run({resgen, "unpack", (dir / "c.res").string(), "-C", (dir / "out").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* f : {"a.txt", "sub/b.bin", "empty"})
        EXPECT_EQ(readFile(dir / "out" / f), readFile(dir / "in" / f)) << f;
}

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

TEST_F(Fixture, VerifyReportsChecksums) {
    ASSERT_EQ(pack({"-o", "c.res", "-C", "in", "a.txt", "sub/b.bin"}).exitCode, 0);
    auto r = run({resgen, "verify", (dir / "c.res").string()});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "2 entries, structure and CRC-32C checksums OK")) << r.out;
    auto bytes = readFile(dir / "c.res");
    const auto a = res::Archive::open(dir / "c.res");
    const std::size_t at = a.byteOffset(1) + 1000;
    bytes[at] = ~bytes[at];
    writeFile(dir / "bad.res", bytes);
    r = run({resgen, "verify", (dir / "bad.res").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "bad.res: entry 2 \"sub/b.bin\"")) << r.err;
    EXPECT_TRUE(contains(r.err, "checksum mismatch")) << r.err;
    // extract checks the entry's checksum too, and leaves no output file behind.
    r = run({resgen, "extract", (dir / "bad.res").string(), "sub/b.bin", "-o",
             (dir / "b.out").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_FALSE(std::filesystem::exists(dir / "b.out"));
    writeFile(dir / "old.res", restest::golden2014());
    r = run({resgen, "verify", (dir / "old.res").string()});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_TRUE(contains(r.out, "no checksums")) << r.out;
}

TEST_F(Fixture, MalformedArchivesExitOneWithDetails) {
    auto b = restest::golden2014();
    b[44] = std::byte{0x7F};  // z's size
    writeFile(dir / "bad.res", b);
    const std::string archive = (dir / "bad.res").string();
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{resgen, "list", archive},
          {resgen, "verify", archive},
          {resgen, "extract", archive, "a"},
          {resread, archive, "a"},
          {resgen, "unpack", archive, "-C", (dir / "o").string()}}) {
        const auto r = run(args);
        EXPECT_EQ(r.exitCode, 1) << args[1];
        EXPECT_TRUE(contains(r.err, "bad.res: entry 2, byte 41: data offset 66 size 127")) << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "o"));
    const auto m = pack({"-o", "x.res", "bad.res"});  // a malformed RES input
    EXPECT_EQ(m.exitCode, 1);
    EXPECT_TRUE(contains(m.err, "entry 2, byte 41")) << m.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.res"));
}

TEST_F(Fixture, UsageErrorsExitTwo) {
    EXPECT_EQ(run({resgen}).exitCode, 2);
    EXPECT_EQ(pack({"--bogus", "in/a.txt"}).exitCode, 2);
    EXPECT_EQ(pack({"in/a.txt", "-o"}).exitCode, 2);
    EXPECT_EQ(run({resgen, "list"}).exitCode, 2);
    EXPECT_EQ(run({resgen, "extract", "x.res"}).exitCode, 2);
    EXPECT_EQ(run({resgen, "unpack"}).exitCode, 2);
    const auto r = run({resgen, "verify", "a", "b"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "usage: resgen verify ARCHIVE")) << r.err;
}

TEST_F(Fixture, NoInputsIsRefusedUnlessAllowEmpty) {
    // `resgen -o x.res $(find ...)` where find matched nothing: x.res must survive.
    writeFile(dir / "x.res", "old contents");
    for (const std::vector<std::string>& args : {std::vector<std::string>{"-o", "x.res"},
                                                 {"-o", "x.res", "-C", "in"},
                                                 {"--replace", "-o", "x.res", "--"}}) {
        const auto r = pack(args);
        EXPECT_EQ(r.exitCode, 2) << args.back();
        EXPECT_TRUE(contains(r.err, "no input FILEs")) << r.err;
        EXPECT_TRUE(contains(r.err, "--allow-empty")) << r.err;
        EXPECT_EQ(readFile(dir / "x.res"), restest::bytesOf("old contents"));
    }
    const auto r = pack({"--allow-empty", "-o", "x.res"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(res::Archive::open(dir / "x.res").entries().empty());
    EXPECT_TRUE(contains(run({resgen, "--help"}).out, "--allow-empty"));
}

TEST_F(Fixture, HelpForEachCommand) {
    for (const std::vector<std::string>& args : {std::vector<std::string>{resgen, "--help"},
                                                 {resgen, "list", "--help"},
                                                 {resgen, "extract", "-h"},
                                                 {resgen, "unpack", "--help"},
                                                 {resgen, "verify", "--help"},
                                                 {resgen, "bake", "--help"},
                                                 {resread, "--help"}}) {
        const auto r = run(args);
        EXPECT_EQ(r.exitCode, 0) << args[1];
        EXPECT_TRUE(contains(r.out, "usage: re")) << r.out;
    }
}

TEST_F(Fixture, HelpListsEveryCommandAndVersionPrintsIt) {
    const auto help = run({resgen, "--help"});
    EXPECT_EQ(help.exitCode, 0);
    // Each on a line of its own, "  SYNOPSIS  summary": the form help2man makes an entry of in
    // the man page (a list run into one paragraph otherwise).
    for (const char* command : {"resgen list", "resgen extract", "resgen unpack", "resgen verify",
                                "resgen bake", "resgen --version"}) {
        const size_t at = help.out.find(std::string("\n  ") + command);
        ASSERT_NE(at, std::string::npos) << command << " missing from:\n" << help.out;
        const std::string line = help.out.substr(at + 1, help.out.find('\n', at + 1) - at - 1);
        const size_t gap = line.find("  ", 2);
        EXPECT_TRUE(gap != std::string::npos && line.find_first_not_of(' ', gap) < line.size())
            << "no summary two spaces after the synopsis: \"" << line << "\"";
    }
    const auto version = run({resgen, "--version"});
    EXPECT_EQ(version.exitCode, 0) << version.err;
    EXPECT_TRUE(version.out.starts_with("resgen ")) << version.out;
    EXPECT_EQ(version.out.find("usage"), std::string::npos) << version.out;
    EXPECT_EQ(version.out.back(), '\n');
}

TEST_F(Fixture, AMistypedCommandIsNamed) {
    writeFile(dir / "x.res", "old contents");
    const auto r = run({resgen, "lst", "x.res"}, dir.path());
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err,
                         "resgen: unknown command 'lst' (commands: list, extract, unpack, "
                         "verify, bake; or files to pack)"))
        << r.err;
    // A file of that name is packed as before; a missing path is a missing input.
    writeFile(dir / "lst", "a file named lst\n");
    EXPECT_EQ(pack({"-o", "lst.res", "lst"}).exitCode, 0);
    EXPECT_NE(res::Archive::open(dir / "lst.res").find("lst"), nullptr);
    const auto missing = pack({"-o", "m.res", "in/nothere.txt"});
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(contains(missing.err, "in/nothere.txt")) << missing.err;
}

TEST_F(Fixture, LeadingDotSlashIsNotPartOfTheName) {
    // What `resgen -C in $(cd in && find . -type f)` passes.
    const auto r = pack({"-o", "dot.res", "-C", "in", "./a.txt", "./sub/b.bin", ".//empty"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto a = res::Archive::open(dir / "dot.res");
    ASSERT_EQ(a.entries().size(), 3u);
    EXPECT_EQ(a.entries()[0].name, "a.txt");
    EXPECT_EQ(a.entries()[1].name, "empty");
    EXPECT_EQ(a.entries()[2].name, "sub/b.bin");
    ASSERT_EQ(pack({"-o", "plain.res", "-C", "in", "a.txt", "sub/b.bin", "empty"}).exitCode, 0);
    EXPECT_EQ(readFile(dir / "dot.res"), readFile(dir / "plain.res"));
    EXPECT_EQ(pack({"-o", "none.res", "./"}).exitCode, 2);
}

TEST_F(Fixture, MissingInputLeavesOldOutputUntouched) {
    writeFile(dir / "out.res", "old contents");
    const auto r = pack({"-o", "out.res", "in/a.txt", "in/missing"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "in/missing: cannot stat")) << r.err;
    EXPECT_EQ(readFile(dir / "out.res"), restest::bytesOf("old contents"));
}

TEST_F(Fixture, FailedWriteLeavesOldOutputAndNoTemporary) {
    writeFile(dir / "out.res", "old contents");
    // A 100 KiB file size limit: the 200 KB entry makes write() fail part way.
    const auto r = run(
        {"/bin/sh", "-c", "ulimit -f 100 && exec " + resgen + " -o out.res -C in sub/b.bin a.txt"},
        dir.path());
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "write failed")) << r.err;
    EXPECT_EQ(readFile(dir / "out.res"), restest::bytesOf("old contents"));
    std::size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
        (void)e;
        ++files;
    }
    EXPECT_EQ(files, 2u);  // in/ and out.res: no temporary left
}

TEST_F(Fixture, WriteToFullDeviceFails) {
    if (!std::filesystem::exists("/dev/full")) GTEST_SKIP();
    const auto r = run({"/bin/sh", "-c", resgen + " -C in sub/b.bin > /dev/full"}, dir.path());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "standard output: write failed")) << r.err;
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
