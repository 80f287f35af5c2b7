#include "vk/huge_pages.hpp"

#include <sys/mman.h>

#include <unistd.h>

#include <cstdint>

namespace crystals::vk {

namespace {
constexpr uintptr_t kHugePage = uintptr_t{2} << 20;
}  // namespace

bool memoryIsProcessMemory(const Device& device) {
    return device.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
}

void adviseHugePages(void* data, size_t bytes) {
    const auto start = reinterpret_cast<uintptr_t>(data);
    const uintptr_t first = (start + kHugePage - 1) & ~(kHugePage - 1);
    const uintptr_t end = (start + bytes) & ~(kHugePage - 1);
    // The result is not checked: EINVAL where transparent huge pages are not built in is the
    // kernel declining advice, not a fault of ours.
    if (end > first) (void)madvise(reinterpret_cast<void*>(first), end - first, MADV_HUGEPAGE);
}

void givePagesBack(void* data, size_t bytes) {
    const auto page = static_cast<uintptr_t>(sysconf(_SC_PAGESIZE));
    const auto start = reinterpret_cast<uintptr_t>(data);
    const uintptr_t first = (start + page - 1) & ~(page - 1);
    const uintptr_t end = (start + bytes) & ~(page - 1);
    // Not checked either: pages kept are only memory not given back, never a wrong result.
    if (end > first) (void)madvise(reinterpret_cast<void*>(first), end - first, MADV_DONTNEED);
}

}  // namespace crystals::vk
