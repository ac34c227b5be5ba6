// The heap set up for transparent huge pages: where the kernel is in THP mode
// "madvise", memory malloc returns afterwards lies in a mapping advised for
// huge pages ("hg" in its VmFlags); IMAGIN_HUGEPAGES=0 leaves the heap alone.
// gtest_discover_tests runs each test in a process of its own.
#include "runtime/platform/HugePages.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace imagin;

namespace {

std::string thpMode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(in, line);
  size_t a = line.find('['), b = line.find(']');
  return a == std::string::npos || b == std::string::npos ? "" : line.substr(a + 1, b - a - 1);
}

// The VmFlags of the mapping that holds address p, from /proc/self/smaps.
std::string flagsOf(const void *p) {
  std::ifstream in("/proc/self/smaps");
  std::string line;
  bool inside = false;
  uintptr_t at = reinterpret_cast<uintptr_t>(p);
  while (std::getline(in, line)) {
    unsigned long lo, hi;
    char dash;
    std::istringstream head(line);
    if (line.find("VmFlags:") == 0) {
      if (inside) return line;
      continue;
    }
    if (head >> std::hex >> lo >> dash >> hi && dash == '-') inside = at >= lo && at < hi;
  }
  return "";
}

bool advisedForHugePages(const void *p) {
  std::string flags = flagsOf(p);
  return flags.find(" hg") != std::string::npos;
}

} // namespace

TEST(HugePages, HeapAdvisedWhereTheKernelWantsIt) {
#if defined(__linux__) && defined(__GLIBC__)
  if (thpMode() != "madvise") GTEST_SKIP() << "THP mode is '" << thpMode() << "', not madvise";
  unsetenv("IMAGIN_HUGEPAGES");
  ASSERT_TRUE(preferHugePages());
  {
    // The first large block starts at the first 2 MiB boundary of the
    // advised part: only its chunk header lies below it, on a small page
    // (without the heap's pad, up to its first 2 MiB would).
    char *first = static_cast<char *>(std::malloc(size_t(8) << 20));
    ASSERT_NE(first, nullptr);
    EXPECT_TRUE(advisedForHugePages(first + 4096)) << flagsOf(first);
    EXPECT_LE((reinterpret_cast<uintptr_t>(first) + 64) % (uintptr_t(2) << 20), uintptr_t(64));
    std::free(first);
  }
  // Large blocks come from the advised heap, not from mmap'd chunks (glibc's
  // default above 128 KiB); so do small ones once the heap's first free
  // stretch, from before the call, is used up.
  for (size_t size : {size_t(8) << 20, size_t(64) << 20}) {
    char *block = static_cast<char *>(std::malloc(size));
    ASSERT_NE(block, nullptr);
    std::memset(block, 1, size);
    EXPECT_TRUE(advisedForHugePages(block + size / 2)) << size << " bytes: " << flagsOf(block);
    std::free(block);
  }
  std::vector<char *> small;
  for (int i = 0; i < 32768; ++i) small.push_back(static_cast<char *>(std::malloc(1024)));
  EXPECT_TRUE(advisedForHugePages(small.back())) << flagsOf(small.back());
  for (char *p : small) std::free(p);
#else
  GTEST_SKIP() << "not glibc on Linux";
#endif
}

TEST(HugePages, OffWithTheEnvironmentVariable) {
  setenv("IMAGIN_HUGEPAGES", "0", 1);
  EXPECT_FALSE(preferHugePages());
  char *block = static_cast<char *>(std::malloc(size_t(64) << 20));
  ASSERT_NE(block, nullptr);
  std::memset(block, 1, 4096);
  EXPECT_FALSE(advisedForHugePages(block));   // a plain mmap'd chunk, as glibc does by default
  std::free(block);
}
