// app/shared/resident_pages: the read-only pages of the loaded objects leave the process's resident
// set and come back unchanged on the next read; writable data and relocated pointers (RELRO)
// are left as they are; the heap still works after its free pages are returned.
#include "app/shared/resident_pages.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>

#include <gtest/gtest.h>

namespace {

constexpr size_t kPage = 4096;
constexpr size_t kBytes = 128 * kPage;
// Its middle half: a read of the data around the table maps the pages near it too (the
// kernel's fault-around, 16 pages by default), so only pages that far from its ends are counted.
constexpr size_t kMiddle = kBytes / 4, kMiddleBytes = kBytes / 2;

// Read-only data of this executable: a file-backed, read-only segment.
struct Table {
    unsigned char bytes[kBytes];
};
constexpr Table makeTable() {
    Table t{};
    for (size_t page = 0; page < kBytes / kPage; ++page)  // two loops: the constexpr step limit
        for (size_t i = 0; i < kPage; ++i)
            t.bytes[page * kPage + i] = static_cast<unsigned char>(i * 7 + page);
    return t;
}
alignas(kPage) constexpr Table kTable = makeTable();

// Pointers the loader relocates (a position-independent executable): RELRO, in a writable
// segment made read-only after relocation, whose pages are private copies.
const char* const kNames[] = {"emerald", "polyhedron", "torus knot"};

int counter = 1;  // writable data

// Pages of [p, p + bytes) mapped in this process, from /proc/self/pagemap's present bit.
size_t presentPages(const void* p, size_t bytes) {
    const int fd = ::open("/proc/self/pagemap", O_RDONLY | O_CLOEXEC);
    if (fd < 0) return SIZE_MAX;
    size_t present = 0;
    const auto first = reinterpret_cast<uintptr_t>(p) / kPage;
    for (uintptr_t page = first; page < first + bytes / kPage; ++page) {
        uint64_t entry = 0;
        if (::pread(fd, &entry, sizeof entry, off_t(page * sizeof entry)) == sizeof entry &&
            (entry >> 63) != 0)
            ++present;
    }
    ::close(fd);
    return present;
}

unsigned long long sum(const volatile unsigned char* bytes, size_t n) {
    unsigned long long s = 0;
    for (size_t i = 0; i < n; ++i) s += bytes[i] * (i % 13 + 1);
    return s;
}

TEST(ResidentPages, ReadOnlyPagesLeaveAndComeBackUnchanged) {
    const auto* bytes = reinterpret_cast<const volatile unsigned char*>(kTable.bytes);
    const unsigned long long before = sum(bytes, kBytes);
    const unsigned char* middle = kTable.bytes + kMiddle;
    ASSERT_EQ(presentPages(middle, kMiddleBytes), kMiddleBytes / kPage) << "read, so mapped";

    // Some of them may be mapped back by the time we look: a fault nearby maps its whole
    // fault-around window (seen on a loaded machine: 12 of the 64 pages), and about one run
    // in six on this kind of machine finds 41 present, whatever the load. The release must
    // give back at least a quarter of them (16 pages); it is tried up to five times, and the
    // test fails when no try does (all 64 stay when nothing is released).
    const size_t all = kMiddleBytes / kPage;
    size_t present = all;
    for (int attempt = 0; attempt < 5 && present > all - 16; ++attempt) {
        const crystals::ReleasedPages released = crystals::releaseLoadedPages();
        EXPECT_GT(released.segments, 0u);
        EXPECT_GE(released.segmentBytes, kBytes);
        present = presentPages(middle, kMiddleBytes);
    }
    EXPECT_LE(present, all - 16) << "the table's pages are given back";

    EXPECT_EQ(sum(bytes, kBytes), before) << "read again from the file, unchanged";
    EXPECT_EQ(presentPages(middle, kMiddleBytes), kMiddleBytes / kPage);
}

TEST(ResidentPages, WritableDataAndRelocatedPointersAreKept) {
    counter = 42;
    crystals::releaseLoadedPages();
    EXPECT_EQ(counter, 42);
    EXPECT_STREQ(kNames[0], "emerald");
    EXPECT_STREQ(kNames[2], "torus knot");
    EXPECT_EQ(std::string(kNames[1]).size(), 10u);
}

TEST(ResidentPages, HeapWorksAfterItsFreePagesAreReturned) {
    auto big = std::make_unique<unsigned char[]>(8 << 20);
    std::memset(big.get(), 0x5a, 8 << 20);
    big.reset();
    crystals::releaseFreeHeap();
    std::string s(1 << 20, 'x');
    EXPECT_EQ(std::count(s.begin(), s.end(), 'x'), 1 << 20);
    EXPECT_GT(crystals::residentBytes(), 0u);
}

}  // namespace
