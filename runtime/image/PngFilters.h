// PNG's row filters (PNG specification §9.2: none, sub, up, average, Paeth)
// and the per-row choice among them that the specification recommends
// (§12.8: the filter whose output, read as signed bytes, has the smallest sum
// of magnitudes). The PNG writer calls chooseFilter for every row; SSE2 (the
// x86-64 baseline) does sixteen bytes at a time, Paeth eight, and the scalar
// definition does the rest and is kept for the tests, which compare the two.
#pragma once

#include <cstddef>
#include <cstdint>

namespace imagin::png {

// Filters `n` bytes of row `cur` with filter `type` (0-4) into `out`; `prev` is
// the row above (all zero for the first row), `bpp` the bytes of a pixel.
// Returns the sum of the output's magnitudes as signed bytes.
uint64_t filterRow(int type, const unsigned char *cur, const unsigned char *prev, size_t n, int bpp,
                   unsigned char *out);

// The same, one byte at a time: the definition filterRow must equal.
uint64_t filterRowScalar(int type, const unsigned char *cur, const unsigned char *prev, size_t n, int bpp,
                         unsigned char *out);

// The filter of least sum (the first such in the order 0-4); its output is
// left in `out`, `scratch` (n bytes) takes the others'.
int chooseFilter(const unsigned char *cur, const unsigned char *prev, size_t n, int bpp, unsigned char *out,
                 unsigned char *scratch);

} // namespace imagin::png
