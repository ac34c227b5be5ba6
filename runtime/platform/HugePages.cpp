// The heap reserved and advised for transparent huge pages (HugePages.h).
#include "runtime/platform/HugePages.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#define IMAGIN_HAVE_GLIBC_HEAP 1
#endif

namespace imagin {

namespace {

// The THP mode the kernel is in: the bracketed word of
// /sys/kernel/mm/transparent_hugepage/enabled ("always [madvise] never").
std::string hugePageMode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  if (!std::getline(in, line)) return "";
  size_t open = line.find('['), close = line.find(']');
  if (open == std::string::npos || close == std::string::npos || close < open) return "";
  return line.substr(open + 1, close - open - 1);
}

} // namespace

bool preferHugePages() {
#ifdef IMAGIN_HAVE_GLIBC_HEAP
  const char *env = std::getenv("IMAGIN_HUGEPAGES");
  if (env && std::strcmp(env, "0") == 0) return false;
  if (hugePageMode() != "madvise") return false;

  // Address space only: 1 GiB, or a quarter of the physical memory if less,
  // so that the kernel's overcommit heuristic never refuses it. (Below the
  // largest trim threshold mallopt takes, INT_MAX bytes, so it is kept.)
  constexpr uintptr_t kHuge = uintptr_t(2) << 20;
  long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
  uintptr_t reserve = uintptr_t(1) << 30;
  if (pages > 0 && pageSize > 0) reserve = std::min<uintptr_t>(reserve, uintptr_t(pages) * uintptr_t(pageSize) / 4);
  if (reserve < 16 * kHuge) return false;

  // Every allocation from the brk heap (mmap'd chunks would get small pages),
  // and a free top of the heap kept, not given back.
  if (!mallopt(M_MMAP_MAX, 0) || !mallopt(M_TRIM_THRESHOLD, INT32_MAX)) return false;
  void *before = sbrk(0);
  void *block = std::malloc(reserve);
  void *after = sbrk(0);
  bool advised = false;
  uintptr_t lo = 0;
  if (block && before != reinterpret_cast<void *>(-1) && after != reinterpret_cast<void *>(-1)) {
    lo = (reinterpret_cast<uintptr_t>(before) + kHuge - 1) & ~(kHuge - 1);
    uintptr_t hi = reinterpret_cast<uintptr_t>(after) & ~(kHuge - 1);
    advised = hi > lo && madvise(reinterpret_cast<void *>(lo), hi - lo, MADV_HUGEPAGE) == 0;
  }
  std::free(block);   // back to the heap's top: reserved, untouched, kept
  if (advised) {
    // The heap's top now starts where the block did, below the first 2 MiB
    // boundary: up to 2 MiB that no huge page can back (the huge page around
    // them would reach below the heap). The first large allocation, a
    // picture, would fault them in 4 KiB at a time: 512 faults, 6 ms on the
    // benchmark machine, before anything is traced. A chunk up to the
    // boundary, taken and never touched (address space only), moves the top
    // there.
    const uintptr_t start = reinterpret_cast<uintptr_t>(block);
    // (Kept in a volatile for the life of the process: a compiler may drop
    // an allocation whose pointer is never used.)
    static void *volatile pad = nullptr;
    if (lo > start + 64) pad = std::malloc(lo - start - 32);
  }
  return advised;
#else
  return false;
#endif
}

} // namespace imagin
