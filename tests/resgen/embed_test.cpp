// resgen_add_archive: the archive packed at build time and embedded with .incbin reads back
// through res::Archive::view, equal to the files, with the data 16-byte aligned in memory.
#include <gtest/gtest.h>

#include <cstdint>

#include "res/archive.hpp"
#include "res/embedded/resgen_test_data.hpp"
#include "support.hpp"

namespace {

TEST(Embed, EntriesEqualTheFiles) {
    const std::span<const std::byte> bytes = res::embedded::resgen_test_data();
    const auto a = res::Archive::view(bytes, "resgen_test_data");
    EXPECT_TRUE(a.hasChecksums());
    ASSERT_EQ(a.entries().size(), 3u);
    for (const char* name : {"empty.txt", "hello.txt", "sub/numbers.txt"}) {
        const res::EntryView* e = a.find(name);
        ASSERT_NE(e, nullptr) << name;
        const auto file = restest::readFile(std::filesystem::path(RESGEN_TEST_DATA) / name);
        EXPECT_TRUE(std::equal(e->data.begin(), e->data.end(), file.begin(), file.end())) << name;
    }
}

TEST(Embed, DataIsAlignedInMemory) {
    const std::span<const std::byte> bytes = res::embedded::resgen_test_data();
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(bytes.data()) % 16, 0u);
    const auto a = res::Archive::view(bytes, "resgen_test_data");
    for (const res::EntryView& e : a.entries())
        EXPECT_EQ(reinterpret_cast<std::uintptr_t>(e.data.data()) % 16, 0u) << e.name;
}

TEST(Embed, NoBuildPathInNames) {
    const auto a = res::Archive::view(res::embedded::resgen_test_data(), "resgen_test_data");
    for (const res::EntryView& e : a.entries()) EXPECT_NE(e.name.front(), '/') << e.name;
}

}  // namespace
