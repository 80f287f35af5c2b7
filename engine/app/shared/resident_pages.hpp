// What start-up leaves resident that no frame needs at once, given back to the kernel. Loading
// the Vulkan drivers maps libLLVM and relocates it (its 9 MiB relocation table, its symbol
// tables, its static constructors all over its text: 43 MiB resident before any shader is
// compiled); the embedded archive's pages stay mapped once the faces are decoded; the heap
// keeps the free pages of the first frame's shader compiles. See docs/performance.md#memory.
#pragma once

#include <cstddef>

namespace crystals {

class Log;

struct ReleasedPages {
    size_t segmentBytes = 0;  // the address ranges dropped (resident or not)
    size_t segments = 0;
};

// Drops the pages of every read-only segment of the executable and the libraries loaded
// (text, read-only data, the relocation and symbol tables; never the relocated data made
// read-only, RELRO, which lies in writable segments): each is the file's own page, so an
// access later maps it again from the page cache, unchanged. Nothing under a debugger (its
// breakpoints are private copies of text pages), nor in an object with text relocations.
ReleasedPages releaseLoadedPages();

// Returns the heap's free pages to the kernel (malloc_trim).
void releaseFreeHeap();

// This process's resident bytes now (/proc/self/statm), 0 when unknown.
size_t residentBytes();

// The moments both programs give pages back, each logged at debug level with the RSS before and
// after: once the device is made (the drivers loaded and relocated), releaseLoadedPages(); once
// the first frame is done (its shaders compiled), that again and releaseFreeHeap(). Not once
// the renderer is made as well: 9 MiB less at the peak of a one-frame run, for 5% more CPU.
enum class StartUpMoment { DeviceMade, FirstFrameDone };
void releaseStartUpPages(const Log& log, StartUpMoment moment);

}  // namespace crystals
