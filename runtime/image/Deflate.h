// A fast deflate encoder (RFC 1951) for the PNG writer's filtered rows.
//
// zlib at level 1 spends most of its time in its Huffman stage: about 85 MB/s
// here, 8-10 ms for a 640x480 picture, which was the larger part of writing
// it. What compresses filtered image rows is repetition at short distances:
// runs of one byte (flat regions, whose filtered bytes are zero) and runs of
// one pixel (a gradient, whose Sub-filtered bytes repeat with the pixel's
// period). This encoder looks for those only, at a few given distances (the
// PNG writer gives a byte, a pixel and two pixels): sixteen bytes at a time
// it finds where four bytes repeat at one of them, measures the match there
// at each and takes the longest, greedily; everything else is a literal. One
// block with its own Huffman codes (length-limited, canonical) covers the
// whole input. On the bench scenes' pictures (640x480) the output is 0.5-10%
// smaller than zlib level 1's, in 1.6-3.5 ms against 8-10 (one thread); the
// unit tests bound its size against zlib's on inputs of several kinds. A
// match at a far distance must be longer (its distance's extra bits cost
// more).
//
// Several encodings can be joined into one stream, as the PNG writer joins
// its strips: an encoding that is not the last ends with an empty stored
// block (what zlib's Z_SYNC_FLUSH writes), so it ends on a byte boundary and
// the next begins a new block there. Matches never reach before the input's
// start, so each encoding depends on its own input only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace imagin::deflate {

// Distances tried at each byte; 1 to 32768 each, at most kMaxDistances.
constexpr int kMaxDistances = 4;

struct Distances {
  int values[kMaxDistances] = {1};
  int count = 1;
};

// Appends the raw deflate encoding of data[0, n) to `out`. With `last`, its
// block is final; otherwise an empty stored block follows it.
void encode(const uint8_t *data, size_t n, const Distances &distances, bool last, std::vector<uint8_t> &out);

} // namespace imagin::deflate
