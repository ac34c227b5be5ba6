// The PNG writer's deflate encoder: every encoding inflates (by zlib, which
// rejects malformed codes) to its input, joined encodings to their
// concatenation, deep Huffman trees are limited to 15 bits, and the sizes
// stay near zlib level 1's on inputs like filtered picture rows.
#include "runtime/image/Deflate.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace imagin {
namespace {

using Bytes = std::vector<uint8_t>;

// Inflates a raw deflate stream; false (with zlib's message) when malformed or
// not ending exactly at the stream's end.
bool inflateRaw(const Bytes &stream, size_t expected, Bytes &out, std::string &why) {
  z_stream z{};
  if (inflateInit2(&z, -15) != Z_OK) return why = "inflateInit2", false;
  out.assign(expected + 64, 0);
  z.next_in = const_cast<Bytef *>(stream.data());
  z.avail_in = uInt(stream.size());
  z.next_out = out.data();
  z.avail_out = uInt(out.size());
  int rc = inflate(&z, Z_FINISH);
  if (rc != Z_STREAM_END) why = std::string("inflate: ") + (z.msg ? z.msg : std::to_string(rc));
  out.resize(out.size() - z.avail_out);
  bool consumedAll = z.avail_in == 0;
  inflateEnd(&z);
  if (rc == Z_STREAM_END && !consumedAll) why = "bytes after the final block";
  return rc == Z_STREAM_END && consumedAll;
}

deflate::Distances distancesOf(std::initializer_list<int> values) {
  deflate::Distances d;
  d.count = 0;
  for (int v : values) d.values[d.count++] = v;
  return d;
}

Bytes encodeAll(const Bytes &data, const deflate::Distances &d) {
  Bytes out;
  deflate::encode(data.data(), data.size(), d, true, out);
  return out;
}

// Inputs of the kinds the writer meets, and the edges of the scan: runs
// longer than a match, a period of a pixel, noise, and every length around
// the 16-byte window.
std::vector<Bytes> sampleInputs() {
  std::mt19937 rng(11);
  std::vector<Bytes> inputs;
  for (size_t n : {0, 1, 2, 3, 4, 5, 7, 8, 12, 13, 15, 16, 17, 29, 31, 33, 100}) {
    Bytes noise(n), zeros(n, 0);
    for (auto &b : noise) b = uint8_t(rng());
    inputs.push_back(noise);
    inputs.push_back(zeros);
  }
  Bytes longRun(100000, 7);
  inputs.push_back(longRun);
  Bytes pixels;   // a gradient's Sub-filtered bytes: one pixel over and over, with breaks
  for (int i = 0; i < 20000; ++i) {
    if (i % 997 == 0) pixels.push_back(uint8_t(rng()));
    pixels.insert(pixels.end(), {1, 2, 255});
  }
  inputs.push_back(pixels);
  Bytes mixed;   // small values, as filtered rows of a rendered picture are
  for (int i = 0; i < 60000; ++i) {
    unsigned r = rng();
    mixed.push_back(r % 7 == 0 ? uint8_t(r >> 8) : r % 3 == 0 ? 0 : uint8_t((r >> 16) % 5));
  }
  inputs.push_back(mixed);
  Bytes all;   // every byte value
  for (int i = 0; i < 4096; ++i) all.push_back(uint8_t(i * 7 + i / 256));
  inputs.push_back(all);
  return inputs;
}

TEST(Deflate, EveryEncodingInflatesToItsInput) {
  for (auto d : {distancesOf({1}), distancesOf({1, 3}), distancesOf({1, 6}), distancesOf({3, 1, 300, 2})}) {
    for (const Bytes &data : sampleInputs()) {
      Bytes back;
      std::string why;
      ASSERT_TRUE(inflateRaw(encodeAll(data, d), data.size(), back, why)) << why << " (" << data.size() << " bytes)";
      EXPECT_EQ(back, data) << data.size() << " bytes";
    }
  }
}

// The writer joins strips: each but the last ends on a byte boundary with an
// empty stored block, and the whole is one stream.
TEST(Deflate, JoinedEncodingsInflateToTheConcatenation) {
  std::vector<Bytes> parts = sampleInputs();
  Bytes stream, expected;
  for (size_t i = 0; i < parts.size(); ++i) {
    const bool last = i + 1 == parts.size();
    Bytes piece;
    deflate::encode(parts[i].data(), parts[i].size(), distancesOf({1, 3}), last, piece);
    if (!last) {
      // The flush: 00 00 ff ff closes every piece that is not the last.
      ASSERT_GE(piece.size(), 4u);
      EXPECT_EQ(Bytes(piece.end() - 4, piece.end()), (Bytes{0x00, 0x00, 0xff, 0xff}));
    }
    stream.insert(stream.end(), piece.begin(), piece.end());
    expected.insert(expected.end(), parts[i].begin(), parts[i].end());
  }
  Bytes back;
  std::string why;
  ASSERT_TRUE(inflateRaw(stream, expected.size(), back, why)) << why;
  EXPECT_EQ(back, expected);
}

// Frequencies in a Fibonacci progression make Huffman's tree as deep as it
// gets (about 25 levels for these counts); deflate allows 15 bits, and zlib
// refuses a code that is longer or not complete.
TEST(Deflate, DeepHuffmanTreesAreLimitedToFifteenBits) {
  Bytes data;
  uint64_t a = 1, b = 1;
  for (int symbol = 0; symbol < 26; ++symbol) {
    // Alternate two values between copies so no run of four forms a match.
    for (uint64_t k = 0; k < a; ++k) data.push_back(uint8_t(symbol * 9 + (k & 1)));
    uint64_t c = a + b;
    a = b, b = c;
  }
  std::shuffle(data.begin(), data.end(), std::mt19937(5));
  ASSERT_GT(data.size(), 300000u);
  Bytes back;
  std::string why;
  ASSERT_TRUE(inflateRaw(encodeAll(data, distancesOf({1})), data.size(), back, why)) << why;
  EXPECT_EQ(back, data);
}

size_t zlibLevel1Size(const Bytes &data) {
  z_stream z{};
  deflateInit2(&z, 1, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY);
  Bytes out(deflateBound(&z, uLong(data.size())) + 64);
  z.next_in = const_cast<Bytef *>(data.data());
  z.avail_in = uInt(data.size());
  z.next_out = out.data();
  z.avail_out = uInt(out.size());
  ::deflate(&z, Z_FINISH);
  size_t n = out.size() - z.avail_out;
  deflateEnd(&z);
  return n;
}

// What the encoder gives up by looking only at a few short distances: on
// runs, on a repeating pixel and on small-valued noise, its size stays within
// 15% of zlib level 1's (it is usually smaller: its codes are fitted to the
// whole input). Inputs whose repetitions are far apart (the every-byte-value
// sequence, period 256) are what it does not find, and are left out.
TEST(Deflate, SizeStaysNearZlibLevelOne) {
  std::vector<Bytes> inputs = sampleInputs();
  int compared = 0;
  for (const Bytes &data : inputs) {
    if (data.size() < 10000) continue;
    size_t ours = encodeAll(data, distancesOf({1, 3, 6})).size(), zlib = zlibLevel1Size(data);
    EXPECT_LE(double(ours), 1.15 * double(zlib) + 16) << data.size() << " bytes: " << ours << " against " << zlib;
    ++compared;
  }
  EXPECT_EQ(compared, 3);
}

} // namespace
} // namespace imagin
