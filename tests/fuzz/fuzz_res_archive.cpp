// Fuzz target: the RES reader on arbitrary bytes, both ways resgen and the engine read: in
// memory (res::Archive::view) and from a file, the table only (res::Archive::openTable, the
// file an in-memory memfd), then every lookup a reader makes. res::Error is the documented
// refusal; anything else is a finding.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "res/archive.hpp"

namespace {

void lookUpEverything(const res::Archive& archive) {
    for (size_t i = 0; i < archive.entries().size(); ++i) {
        const res::EntryView& entry = archive.entries()[i];
        if (archive.find(entry.name) == nullptr) __builtin_trap();  // listed but not found
        (void)archive.byteOffset(i);
        (void)archive.dataSize(i);
        (void)archive.recordedCrc(i);
    }
    archive.verify();
}

// The bytes as a regular file that lives in memory, through its /proc/self/fd path.
void readTableFromAFile(const uint8_t* data, size_t size) {
    static const int file = ::memfd_create("fuzz.res", 0);
    if (file < 0 || ::ftruncate(file, 0) != 0) __builtin_trap();
    for (size_t done = 0; done < size;) {
        const ssize_t n = ::pwrite(file, data + done, size - done, off_t(done));
        if (n <= 0) __builtin_trap();
        done += size_t(n);
    }
    try {
        lookUpEverything(res::Archive::openTable("/proc/self/fd/" + std::to_string(file)));
    } catch (const res::Error&) {
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // A copy aligned as a mapping is: the reader relies on the 16-byte alignment that mappings and
    // embedded archives have.
    std::vector<std::max_align_t> aligned(size / sizeof(std::max_align_t) + 1);
    auto* bytes = reinterpret_cast<std::byte*>(aligned.data());
    for (size_t i = 0; i < size; ++i) bytes[i] = static_cast<std::byte>(data[i]);
    try {
        lookUpEverything(res::Archive::view({bytes, size}, "fuzz.res"));
    } catch (const res::Error&) {
    }
    readTableFromAFile(data, size);
    return 0;
}
