// Read-only file mappings and their resident pages (FilePages.h).
#include "runtime/platform/FilePages.h"

#include <cstdint>
#include <cstdio>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#define IMAGIN_HAVE_PROC_MAPS 1
#endif

namespace imagin {

bool isReadOnlyFileMapping(const void *begin, size_t size) {
#ifdef IMAGIN_HAVE_PROC_MAPS
  if (!begin || size == 0) return false;
  const uintptr_t lo = reinterpret_cast<uintptr_t>(begin), hi = lo + size;
  if (hi < lo) return false;
  FILE *maps = std::fopen("/proc/self/maps", "r");
  if (!maps) return false;
  // Lines: "start-end perms offset dev inode [path]". The range may span
  // adjacent lines of one file when the loader split a segment; it is
  // accepted only inside a single line, the case of the loader's rodata.
  bool found = false;
  char line[512];
  while (std::fgets(line, sizeof line, maps)) {
    unsigned long start = 0, end = 0, inode = 0;
    char perms[8] = {};
    if (std::sscanf(line, "%lx-%lx %7s %*s %*s %lu", &start, &end, perms, &inode) != 4) continue;
    if (lo < start || hi > end) continue;
    found = perms[0] == 'r' && perms[1] == '-' && perms[3] == 'p' && inode != 0;
    break;
  }
  std::fclose(maps);
  return found;
#else
  (void)begin;
  (void)size;
  return false;
#endif
}

void dropFilePages(const void *begin, size_t size) {
#ifdef IMAGIN_HAVE_PROC_MAPS
  const long page = sysconf(_SC_PAGESIZE);
  if (page <= 0) return;
  const uintptr_t mask = uintptr_t(page) - 1;
  uintptr_t lo = (reinterpret_cast<uintptr_t>(begin) + mask) & ~mask;
  uintptr_t hi = (reinterpret_cast<uintptr_t>(begin) + size) & ~mask;
  if (hi > lo) madvise(reinterpret_cast<void *>(lo), hi - lo, MADV_DONTNEED);
#else
  (void)begin;
  (void)size;
#endif
}

} // namespace imagin
