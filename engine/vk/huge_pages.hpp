// Transparent huge pages for the large allocations of a CPU device (lavapipe), where device
// memory is the process's own: a fresh 4 KiB page costs a page fault on first touch, and the
// start-up's first writes of the cube map, its staging buffers and the targets took a third of
// a one-frame run in faults. 2 MiB pages take a five-hundredth of them. And the other way:
// the pages of a range given back to the allocator (vk/allocator.hpp) are returned at once, as
// freeing an allocation of its own returned them.
#pragma once

#include <cstddef>

#include "vk/device.hpp"

namespace crystals::vk {

// Whether `device`'s memory is the process's own: a CPU device.
bool memoryIsProcessMemory(const Device& device);

// Advises the kernel to back the 2 MiB-aligned part of [data, data + bytes) with huge pages
// (madvise MADV_HUGEPAGE). Only advice: where the kernel's transparent huge pages are off, the
// range keeps small pages and nothing else changes.
void adviseHugePages(void* data, size_t bytes);

// Gives the whole pages inside [data, data + bytes) back to the kernel (madvise MADV_DONTNEED):
// for a range of a CPU device's memory that no resource uses any more, whose bytes are not
// needed again. A later resource there faults in fresh pages, as a new allocation would.
void givePagesBack(void* data, size_t bytes);

}  // namespace crystals::vk
