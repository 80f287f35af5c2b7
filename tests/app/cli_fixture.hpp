// What the tests of the crystals program's bad inputs and its contract on the command line
// (cli_*_test.cpp) share: each test runs the program in a temporary folder of its own (kept
// when the test fails), its stdout and stderr in one log per run.
#pragma once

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

#include "support/expect_contains.hpp"
#include "support/image_compare.hpp"
#include "support/logged_runs.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace cli_tests {

using crystals::test::readFile;
using crystals::test::Result;

inline void writeFile(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

class Cli : public crystals::test::LoggedRuns {
  protected:
    // crystals ARGS, in the test's folder, with `env` changes; each run logs to runN.log.
    Result run(std::vector<std::string> args,
               std::map<std::string, std::optional<std::string>> env = {}) {
        args.insert(args.begin(), CRYSTALS_BIN);
        return runLogged(args, {.env = std::move(env)});
    }

    static std::vector<std::string> headlessArgs(std::vector<std::string> args) {
        std::vector<std::string> all = {CRYSTALS_BIN, "--headless", "--validate", "--gpu",
                                        "llvmpipe",   "--size",     "64x36"};
        all.insert(all.end(), args.begin(), args.end());
        return all;
    }

    // `r` exited `status`, its output holding each of `parts`.
    static void expectExit(const Result& r, int status, const std::vector<std::string>& parts) {
        EXPECT_EQ(r.status, status);
        for (const std::string& part : parts) EXPECT_CONTAINS(r.output, part);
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
};

// A whole PNG and nothing else: the signature first, the IEND chunk last.
inline void expectOnlyAPng(const std::string& bytes) {
    const std::string signature = "\x89PNG\r\n\x1a\n";
    const std::string iend = std::string("IEND\xae\x42\x60\x82", 8);
    ASSERT_GT(bytes.size(), signature.size() + iend.size()) << "got " << bytes.size() << " bytes";
    EXPECT_EQ(bytes.substr(0, signature.size()), signature);
    EXPECT_EQ(bytes.substr(bytes.size() - iend.size()), iend);
}

}  // namespace cli_tests
