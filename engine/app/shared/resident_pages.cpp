#include "app/shared/resident_pages.hpp"

#include <elf.h>
#include <link.h>
#include <malloc.h>
#include <sys/auxv.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/log.hpp"

namespace crystals {
namespace {

// A debugger's breakpoints are private copies of text pages: dropping them would lose them.
bool traced() {
    std::FILE* status = std::fopen("/proc/self/status", "re");
    if (!status) return true;  // unknown: leave everything as it is
    char line[256];
    long tracer = 0;
    while (std::fgets(line, sizeof line, status))
        if (std::sscanf(line, "TracerPid: %ld", &tracer) == 1) break;
    std::fclose(status);
    return tracer != 0;
}

// An object relocated in its text has private copies there too.
bool hasTextRelocations(const dl_phdr_info& info) {
    for (ElfW(Half) i = 0; i < info.dlpi_phnum; ++i) {
        if (info.dlpi_phdr[i].p_type != PT_DYNAMIC) continue;
        const auto* d =
            reinterpret_cast<const ElfW(Dyn)*>(info.dlpi_addr + info.dlpi_phdr[i].p_vaddr);
        for (; d->d_tag != DT_NULL; ++d)
            if (d->d_tag == DT_TEXTREL || (d->d_tag == DT_FLAGS && (d->d_un.d_val & DF_TEXTREL)))
                return true;
    }
    return false;
}

int dropReadOnlySegments(dl_phdr_info* info, size_t, void* data) {
    auto& released = *static_cast<ReleasedPages*>(data);
    const uintptr_t page = uintptr_t(::sysconf(_SC_PAGESIZE));
    // The vDSO is the kernel's, not a file's.
    const uintptr_t vdso = getauxval(AT_SYSINFO_EHDR);
    const auto phdr = reinterpret_cast<uintptr_t>(info->dlpi_phdr);
    if (vdso != 0 && phdr >= vdso && phdr < vdso + page) return 0;
    if (hasTextRelocations(*info)) return 0;
    for (ElfW(Half) i = 0; i < info->dlpi_phnum; ++i) {
        const ElfW(Phdr)& p = info->dlpi_phdr[i];
        if (p.p_type != PT_LOAD || (p.p_flags & PF_W) != 0) continue;
        // Whole pages only: one shared with a writable segment is that segment's.
        const uintptr_t start = (info->dlpi_addr + p.p_vaddr + page - 1) & ~(page - 1);
        const uintptr_t end = (info->dlpi_addr + p.p_vaddr + p.p_memsz) & ~(page - 1);
        if (end <= start) continue;
        if (::madvise(reinterpret_cast<void*>(start), end - start, MADV_DONTNEED) == 0) {
            released.segmentBytes += end - start;
            ++released.segments;
        }
    }
    return 0;
}

}  // namespace

ReleasedPages releaseLoadedPages() {
    ReleasedPages released;
    if (!traced()) dl_iterate_phdr(dropReadOnlySegments, &released);
    return released;
}

void releaseFreeHeap() {
    ::malloc_trim(0);
}

size_t residentBytes() {
    std::FILE* statm = std::fopen("/proc/self/statm", "re");
    if (!statm) return 0;
    unsigned long size = 0, resident = 0;
    const int read = std::fscanf(statm, "%lu %lu", &size, &resident);
    std::fclose(statm);
    return read == 2 ? size_t(resident) * size_t(::sysconf(_SC_PAGESIZE)) : 0;
}

namespace {

void logReleased(const Log& log, const char* when, size_t before, const ReleasedPages& pages) {
    char line[200];
    std::snprintf(line, sizeof line,
                  "memory: RSS %.1f -> %.1f MiB %s (read-only pages of %zu segments given back)",
                  double(before) / (1 << 20), double(residentBytes()) / (1 << 20), when,
                  pages.segments);
    log.debug(line);
}

}  // namespace

void releaseStartUpPages(const Log& log, StartUpMoment moment) {
    const size_t before = residentBytes();
    const ReleasedPages pages = releaseLoadedPages();
    if (moment == StartUpMoment::FirstFrameDone) releaseFreeHeap();
    const char* when = moment == StartUpMoment::DeviceMade
                           ? "once the device is made"
                           : "after the first frame, with the heap's free pages";
    logReleased(log, when, before, pages);
}

}  // namespace crystals
