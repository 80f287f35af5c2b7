// A fresh folder under the system's temporary folder, for everything a test writes. When the
// running GoogleTest test has failed (or, for a folder of a whole suite, any of its tests), it
// is kept and its path printed; otherwise it is removed with everything in it. Header-only:
// the resgen and shader tests use it without the image helpers.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace crystals::test {

// Whether what is running now has failed: the current test, else the current suite (its
// SetUpTestSuite and TearDownTestSuite run outside any test), else the whole program.
inline bool runningTestFailed() {
    const testing::UnitTest& unit = *testing::UnitTest::GetInstance();
    if (const testing::TestInfo* test = unit.current_test_info()) return test->result()->Failed();
    if (const testing::TestSuite* suite = unit.current_test_suite()) return suite->Failed();
    return unit.Failed();
}

class TempDir {
  public:
    // `remove`: a helper's scratch folder, removed whatever the outcome.
    enum class OnFailure { keep, remove };

    explicit TempDir(OnFailure onFailure = OnFailure::keep) : onFailure_(onFailure) {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "crystals-test-XXXXXX").string();
        if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
        path_ = pattern;
    }
    ~TempDir() {
        if (onFailure_ == OnFailure::keep && runningTestFailed()) {
            std::printf("kept for inspection: %s\n", path_.c_str());
            std::fflush(stdout);
            return;
        }
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::filesystem::path& p) const { return path_ / p; }

  private:
    OnFailure onFailure_;
    std::filesystem::path path_;
};

}  // namespace crystals::test
