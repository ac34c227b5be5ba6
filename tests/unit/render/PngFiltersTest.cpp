// The PNG writer's row filters: the SIMD forms against the scalar definition,
// and the choice among them.
#include "runtime/image/PngFilters.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

namespace imagin {
namespace {

// Rows of every length up to 70 bytes at 3 and 6 bytes a pixel (8- and
// 16-bit RGB): random bytes, and bytes near 0 and 255 where the average's
// rounding and Paeth's ties are decided.
TEST(PngFilters, EveryFilterEqualsTheScalarDefinition) {
  std::mt19937 rng(7);
  for (int bpp : {3, 6}) {
    for (size_t n = size_t(bpp); n <= 70; ++n) {
      for (int pattern = 0; pattern < 3; ++pattern) {
        std::vector<unsigned char> cur(n), prev(n);
        for (size_t i = 0; i < n; ++i) {
          unsigned r = rng();
          if (pattern == 0) {
            cur[i] = (unsigned char)r, prev[i] = (unsigned char)(r >> 8);
          } else {
            const unsigned char base = pattern == 1 ? 0 : 250;
            cur[i] = (unsigned char)(base + (r & 5)), prev[i] = (unsigned char)(base + ((r >> 4) & 5));
          }
        }
        for (int type = 0; type < 5; ++type) {
          std::vector<unsigned char> fast(n, 0xaa), slow(n, 0x55);
          const uint64_t fastSum = png::filterRow(type, cur.data(), prev.data(), n, bpp, fast.data());
          const uint64_t slowSum = png::filterRowScalar(type, cur.data(), prev.data(), n, bpp, slow.data());
          ASSERT_EQ(fast, slow) << "filter " << type << ", " << n << " bytes, " << bpp << " a pixel";
          ASSERT_EQ(fastSum, slowSum) << "filter " << type << ", " << n << " bytes";
        }
      }
    }
  }
}

TEST(PngFilters, MagnitudesAreOfSignedBytes) {
  // Filter 0 leaves the bytes: 0x80 is -128, 0xff is -1, 0x7f is 127.
  std::vector<unsigned char> row(32, 0), prev(32, 0), out(32);
  row[0] = 0x80, row[5] = 0xff, row[20] = 0x7f, row[31] = 0x81;
  EXPECT_EQ(png::filterRow(0, row.data(), prev.data(), row.size(), 3, out.data()), 128u + 1u + 127u + 127u);
}

TEST(PngFilters, TheChoiceIsTheSmallestSumAndLeavesItsOutput) {
  // A horizontal ramp, 7 a pixel: sub leaves sevens after the first pixel;
  // up (the row above is equal) leaves zeros, as Paeth does, and comes first.
  const size_t n = 48;
  std::vector<unsigned char> row(n), prev(n), out(n), scratch(n);
  for (size_t i = 0; i < n; ++i) row[i] = prev[i] = (unsigned char)(i / 3 * 7);
  EXPECT_EQ(png::chooseFilter(row.data(), prev.data(), n, 3, out.data(), scratch.data()), 2);
  EXPECT_EQ(out, std::vector<unsigned char>(n, 0));
  // The first row (nothing above): sub leaves sevens, as Paeth does, and comes first.
  std::vector<unsigned char> zero(n, 0);
  EXPECT_EQ(png::chooseFilter(row.data(), zero.data(), n, 3, out.data(), scratch.data()), 1);
  for (size_t i = 0; i < n; ++i) EXPECT_EQ(out[i], i < 3 ? 0 : 7) << i;
}

} // namespace
} // namespace imagin
