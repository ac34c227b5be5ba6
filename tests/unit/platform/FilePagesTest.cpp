// Read-only file mappings recognised, and their pages given back without
// losing their contents (runtime/platform/FilePages.h).
#include "runtime/platform/FilePages.h"
#include "tests/unit/platform/ResidentKb.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

using namespace imagin;

namespace {

// A temporary file of `size` bytes (byte i is i * 7 + 3 mod 256), mapped.
class MappedFile {
public:
  MappedFile(size_t size, int prot) : size_(size) {
    char name[] = "/tmp/imagin_filepages_XXXXXX";
    int fd = mkstemp(name);
    EXPECT_GE(fd, 0);
    unlink(name);
    std::vector<unsigned char> bytes(size);
    for (size_t i = 0; i < size; ++i) bytes[i] = static_cast<unsigned char>(i * 7 + 3);
    EXPECT_EQ(write(fd, bytes.data(), size), static_cast<ssize_t>(size));
    data_ = mmap(nullptr, size, prot, MAP_PRIVATE, fd, 0);
    EXPECT_NE(data_, MAP_FAILED);
    close(fd);
  }
  ~MappedFile() { munmap(data_, size_); }
  const unsigned char *bytes() const { return static_cast<const unsigned char *>(data_); }
  size_t size() const { return size_; }
  // Every byte as written; reading them also makes them resident.
  bool intact() const {
    for (size_t i = 0; i < size_; ++i)
      if (bytes()[i] != static_cast<unsigned char>(i * 7 + 3)) return false;
    return true;
  }

private:
  size_t size_;
  void *data_;
};

const char kLiteral[] = "bytes of the test binary's read-only data";

} // namespace

TEST(FilePages, ReadOnlyDataOfTheBinaryIsAFileMapping) {
  EXPECT_TRUE(isReadOnlyFileMapping(kLiteral, sizeof kLiteral));
}

TEST(FilePages, HeapStackAndWritableMappingsAreNot) {
  auto heap = std::make_unique<char[]>(1 << 16);
  EXPECT_FALSE(isReadOnlyFileMapping(heap.get(), 1 << 16));
  char stack[64] = {};
  EXPECT_FALSE(isReadOnlyFileMapping(stack, sizeof stack));
  MappedFile writable(1 << 16, PROT_READ | PROT_WRITE);
  EXPECT_FALSE(isReadOnlyFileMapping(writable.bytes(), writable.size()));
  EXPECT_FALSE(isReadOnlyFileMapping(nullptr, 16));
}

TEST(FilePages, ARangeBeyondItsMappingIsRefused) {
  MappedFile file(1 << 16, PROT_READ);
  EXPECT_TRUE(isReadOnlyFileMapping(file.bytes(), file.size()));
  EXPECT_TRUE(isReadOnlyFileMapping(file.bytes() + 100, 1000));
  EXPECT_FALSE(isReadOnlyFileMapping(file.bytes(), file.size() + 4096));
}

TEST(FilePages, DroppedPagesLeaveResidencyAndComeBackIntact) {
  MappedFile file(size_t(8) << 20, PROT_READ);
  ASSERT_TRUE(file.intact());
  EXPECT_GE(test::residentKb(file.bytes()), 8 * 1024 - 64);
  // All but the first and last partial pages of an unaligned range go.
  dropFilePages(file.bytes() + 1, file.size() - 2);
  EXPECT_LE(test::residentKb(file.bytes()), 16);
  EXPECT_TRUE(file.intact());
}
