// resgen's command line: usage errors exit 2, no inputs unless --allow-empty, --help for each
// command and the list of commands, --version, a mistyped command named.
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

}  // namespace
