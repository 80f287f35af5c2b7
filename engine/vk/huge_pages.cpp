#include "vk/huge_pages.hpp"

#include <sys/mman.h>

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

}  // namespace crystals::vk
