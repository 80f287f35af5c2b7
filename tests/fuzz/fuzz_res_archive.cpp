// Fuzz target: the RES reader (res::Archive::view) on arbitrary bytes, then every lookup a
// reader makes. res::Error is the documented refusal; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "res/archive.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // A copy aligned as a mapping is: the reader relies on the 16-byte alignment that mappings and
    // embedded archives have.
    std::vector<std::max_align_t> aligned(size / sizeof(std::max_align_t) + 1);
    auto* bytes = reinterpret_cast<std::byte*>(aligned.data());
    for (size_t i = 0; i < size; ++i) bytes[i] = static_cast<std::byte>(data[i]);
    try {
        res::Archive archive = res::Archive::view({bytes, size}, "fuzz.res");
        for (size_t i = 0; i < archive.entries().size(); ++i) {
            const res::EntryView& entry = archive.entries()[i];
            if (archive.find(entry.name) == nullptr) __builtin_trap();  // listed but not found
            (void)archive.byteOffset(i);
            (void)archive.recordedCrc(i);
        }
        archive.verify();
    } catch (const res::Error&) {
    }
    return 0;
}
