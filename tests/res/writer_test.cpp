// res::Writer: golden bytes from the spec, the 2014 reading rules, round trips over random
// sets, determinism, merging and write failures (its checksums: checksums_test.cpp).
#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "golden.hpp"
#include "res/archive.hpp"
#include "res/crc32c.hpp"
#include "res/entry_name.hpp"
#include "res/writer.hpp"
#include "support.hpp"
#include "written_archives.hpp"

namespace {

using namespace restest;

// The 2014 reading rules, written separately from res::Archive: walk the table, take each
// entry's bytes at its offset. The reserved entry is just another entry to this reader.
std::map<std::string, std::vector<std::byte>> read2014(std::span<const std::byte> b) {
    std::map<std::string, std::vector<std::byte>> out;
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(b.data()), 3), "RES");
    EXPECT_EQ(unsigned(b[3]), 1u);
    const std::uint32_t count = get32(b, 4);
    std::size_t p = 8;
    std::string previous;
    for (std::uint32_t i = 0; i < count; ++i) {
        const std::uint32_t n = get32(b, p);
        std::string name(reinterpret_cast<const char*>(b.data() + p + 4), n);
        p += 4 + n;
        const std::uint32_t size = get32(b, p), offset = get32(b, p + 4);
        p += 8;
        EXPECT_LT(previous, name) << "table sorted by name";
        previous = name;
        out[name].assign(b.begin() + offset, b.begin() + offset + size);
    }
    return out;
}

TEST(Writer, GoldenWithoutChecksums) {
    TempDir dir;
    EXPECT_EQ(writeToFile(threeEntries({.checksums = false}), dir / "x.res"),
              restest::goldenAligned());
}

TEST(Writer, GoldenWithChecksums) {
    TempDir dir;
    auto expected = restest::goldenWithChecksums();
    put32(expected, 120, res::crc32c(std::span(expected).first(75)));
    put32(expected, 124, res::crc32c(bytesOf("hi")));
    put32(expected, 128, 0);  // CRC-32C of nothing
    put32(expected, 132, res::crc32c(bytesOf("xyz")));
    EXPECT_EQ(writeToFile(threeEntries({}), dir / "x.res"), expected);
}

TEST(Writer, OurArchivesFollowThe2014Rules) {
    TempDir dir;
    const auto bytes = writeToFile(threeEntries({}), dir / "x.res");
    const auto entries = read2014(bytes);
    ASSERT_EQ(entries.size(), 4u);
    EXPECT_EQ(entries.at("a"), bytesOf("hi"));
    EXPECT_TRUE(entries.at("b/c").empty());
    EXPECT_EQ(entries.at("z"), bytesOf("xyz"));
    EXPECT_EQ(entries.count(".res-checksums"), 1u);
}

TEST(Writer, EmptyArchive) {
    TempDir dir;
    res::Writer w({.checksums = false});
    EXPECT_EQ(writeToFile(w, dir / "e.res"),
              restest::hexBytes({0x52, 0x45, 0x53, 0x01, 0, 0, 0, 0}));
    res::Writer c;
    const auto a = res::Archive::open([&] {
        writeToFile(c, dir / "c.res");
        return dir / "c.res";
    }());
    EXPECT_TRUE(a.entries().empty());
    EXPECT_TRUE(a.hasChecksums());
}

// Random names: ASCII, UTF-8 (2-, 3- and 4-byte sequences) and '/', some very long.
std::string randomName(std::mt19937& rng, std::size_t maxLength) {
    static const std::vector<std::string> pieces = {"a", "Z", "0", "_",    "-",  ".",    "/",
                                                    " ", "é", "ß", "日本", "語", "🙂", "x"};
    const std::size_t length = 1 + rng() % maxLength;
    for (;;) {  // only names an archive may hold (res/entry_name.hpp)
        std::string s;
        while (s.size() < length) s += pieces[rng() % pieces.size()];
        if (res::entryNameProblem(s).empty()) return s;
    }
}

TEST(Writer, RoundTripsRandomSets) {
    TempDir dir;
    for (unsigned seed = 0; seed < 12; ++seed) {
        std::mt19937 rng(seed);
        std::map<std::string, std::vector<std::byte>> want;
        const std::size_t count = seed == 0 ? 0 : rng() % 40;
        while (want.size() < count) {
            std::size_t size = rng() % 3 == 0 ? 0 : rng() % 5000;
            if (seed == 5 && want.empty()) size = 3 * 1024 * 1024 + 5;  // multi-MiB
            want.emplace(randomName(rng, rng() % 4 == 0 ? 2000 : 40),
                         restest::randomBytes(size, static_cast<unsigned>(rng())));
        }
        res::Writer w;
        for (const auto& [name, data] : want) w.addBytes(name, data, "memory");
        const auto path = dir / ("r" + std::to_string(seed) + ".res");
        const auto bytes = writeToFile(w, path);
        EXPECT_EQ(bytes.size(), w.archiveSize());
        const auto a = res::Archive::open(path);  // full check: checksums too
        ASSERT_EQ(a.entries().size(), want.size()) << seed;
        std::size_t i = 0;
        for (const auto& [name, data] : want) {
            const res::EntryView& e = a.entries()[i];
            EXPECT_EQ(e.name, name);
            EXPECT_TRUE(std::equal(e.data.begin(), e.data.end(), data.begin(), data.end()));
            EXPECT_EQ(a.byteOffset(i) % 16, 0u) << name;
            EXPECT_EQ(a.find(name), &e);
            ++i;
        }
        // The independent 2014-rules reader sees the same data.
        auto old = read2014(bytes);
        old.erase(".res-checksums");
        EXPECT_EQ(old, want) << seed;
    }
}

TEST(Writer, RoundTripsFilesWithLongAndUtf8Names) {
    TempDir dir;
    std::map<std::string, std::vector<std::byte>> want = {
        {std::string(200, 'l') + "/" + std::string(200, 'm') + "/" + std::string(250, 'n'),
         restest::randomBytes(123, 1)},
        {"textures/ciel-nuageux/été.png", restest::randomBytes(4 * 1024 * 1024 + 1, 2)},
        {"日本語/🙂.bin", {}},
    };
    res::Writer w;
    for (const auto& [name, data] : want) {
        restest::writeFile(dir / "in" / name, data);
        w.addFile(name, dir / "in" / name);
    }
    const auto buffered = writeToFile(w, dir / "f.res");
    EXPECT_EQ(writeToFile(w, dir / "k.res", O_RDWR), buffered);
    const auto a = res::Archive::open(dir / "k.res");
    ASSERT_EQ(a.entries().size(), 3u);
    for (const auto& [name, data] : want) {
        const auto* e = a.find(name);
        ASSERT_NE(e, nullptr) << name;
        EXPECT_TRUE(std::equal(e->data.begin(), e->data.end(), data.begin(), data.end()));
    }
}

TEST(Writer, DeterministicWhateverTheOrderAndTimes) {
    TempDir dir;
    restest::writeFile(dir / "p", "pp");
    restest::writeFile(dir / "q", "qqq");
    res::Writer w1;
    w1.addFile("p", dir / "p");
    w1.addFile("q", dir / "q");
    const auto first = writeToFile(w1, dir / "1.res");
    std::filesystem::last_write_time(
        dir / "p", std::filesystem::file_time_type::clock::now() - std::chrono::hours(50));
    res::Writer w2;
    w2.addFile("q", dir / "q");
    w2.addFile("p", dir / "p");
    EXPECT_EQ(writeToFile(w2, dir / "2.res"), first);
}

TEST(Writer, MergesArchivesIncluding2014Ones) {
    TempDir dir;
    restest::writeFile(dir / "old.res", restest::golden2014());
    restest::writeFile(dir / "extra", "more");
    res::Writer w;
    w.addInput("old.res", dir / "old.res");
    w.addInput("extra", dir / "extra");
    writeToFile(w, dir / "m.res");
    res::Writer again;  // merging a merged archive (with checksums) drops and redoes them
    again.addInput("m.res", dir / "m.res");
    writeToFile(again, dir / "m2.res");
    EXPECT_EQ(restest::readFile(dir / "m2.res"), restest::readFile(dir / "m.res"));
    const auto a = res::Archive::open(dir / "m2.res");
    ASSERT_EQ(a.entries().size(), 4u);
    EXPECT_EQ(a.entries()[0].name, "a");
    EXPECT_EQ(a.entries()[3].name, "z");
    ASSERT_NE(a.find("extra"), nullptr);
    EXPECT_EQ(a.find("extra")->data.size(), 4u);
}

TEST(Writer, DuplicateNamesNameBothSources) {
    TempDir dir;
    restest::writeFile(dir / "old.res", restest::golden2014());
    restest::writeFile(dir / "z", "new z");
    res::Writer w;
    w.addInput("old.res", dir / "old.res", "old.res");
    try {
        w.addFile("z", dir / "z", "dir/z");
        FAIL();
    } catch (const res::Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("duplicate entry name \"z\""), std::string::npos) << m;
        EXPECT_NE(m.find("old.res (entry 2)"), std::string::npos) << m;
        EXPECT_NE(m.find("dir/z"), std::string::npos) << m;
    }
    res::Writer r({.replace = true});
    r.addInput("old.res", dir / "old.res");
    r.addFile("z", dir / "z");
    writeToFile(r, dir / "r.res");
    const auto a = res::Archive::open(dir / "r.res");
    EXPECT_EQ(a.find("z")->data.size(), 5u);  // the last one kept
}

TEST(Writer, RefusesBadNamesAndInputs) {
    TempDir dir;
    res::Writer w;
    EXPECT_THROW(w.addBytes("", {}, "x"), res::Error);
    EXPECT_THROW(w.addBytes(std::string("a\0b", 3), {}, "x"), res::Error);
    EXPECT_THROW(w.addBytes(".res-checksums", {}, "x"), res::Error);
    // The one rule resgen unpack also applies: nothing is packed that it would refuse.
    for (const char* bad : {"/etc/evil", "../a.txt", "x/../../evil", "..", "ok/..", "dir/"}) {
        try {
            w.addBytes(bad, {}, "x");
            ADD_FAILURE() << "packed " << bad;
        } catch (const res::Error& e) {
            EXPECT_NE(std::string(e.what()).find(res::entryNameProblem(bad)), std::string::npos)
                << e.what();
        }
    }
    for (const char* good : {"a..b", "..a/b", "a/...", "x/.hidden"})
        EXPECT_NO_THROW(w.addBytes(good, {}, "x")) << good;
    EXPECT_THROW(w.addFile("m", dir / "missing"), res::Error);
    EXPECT_THROW(w.addFile("d", dir.path()), res::Error);
    restest::writeFile(dir / "bad.res", "RES\x01\xFF\xFF\xFF\xFF");
    EXPECT_THROW(w.addInput("bad.res", dir / "bad.res"), res::Error);
}

TEST(Writer, RefusesArchivesPast4GiB) {
    TempDir dir;
    res::Writer w;
    for (const char* name : {"s1", "s2"}) {  // sparse: no disk space used
        const int fd = ::open((dir / name).c_str(), O_WRONLY | O_CREAT, 0644);
        ASSERT_EQ(::ftruncate(fd, 3ll << 30), 0);
        ::close(fd);
        w.addFile(name, dir / name);
    }
    EXPECT_THROW(w.archiveSize(), res::Error);
    const int fd = ::open((dir / "out").c_str(), O_WRONLY | O_CREAT, 0644);
    EXPECT_THROW(w.write(fd, "out"), res::Error);
    ::close(fd);
    EXPECT_EQ(std::filesystem::file_size(dir / "out"), 0u);  // refused before writing
}

TEST(Writer, WriteFailureIsAnError) {
    const int fd = ::open("/dev/full", O_WRONLY);
    if (fd < 0) GTEST_SKIP() << "no /dev/full";
    const auto big = restest::randomBytes(1 << 20, 4);
    res::Writer w;
    w.addBytes("big", big, "big");
    try {
        w.write(fd, "/dev/full");
        FAIL();
    } catch (const res::Error& e) {
        EXPECT_NE(std::string(e.what()).find("/dev/full: write failed"), std::string::npos);
    }
    ::close(fd);
}

}  // namespace
