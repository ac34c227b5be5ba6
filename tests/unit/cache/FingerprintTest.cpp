// The fingerprint behind cache keys: equal for equal bytes however they are
// fed, different for (nearly) any difference, including where one string
// ends and the next begins.
#include "runtime/math/Fingerprint.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

using namespace imagin;

namespace {
std::string printOf(std::string_view bytes) {
  Fingerprint f;
  f.add(bytes.data(), bytes.size());
  return f.hex();
}
} // namespace

TEST(Fingerprint, SameBytesInAnyPiecesGiveTheSamePrint) {
  std::string data;
  for (int i = 0; i < 1000; ++i) data.push_back(char(i * 37 + 11));
  const std::string whole = printOf(data);
  EXPECT_EQ(whole.size(), 32u);
  for (size_t cut : {1u, 3u, 7u, 8u, 9u, 500u, 999u}) {
    Fingerprint f;
    f.add(data.data(), cut);
    f.add(data.data() + cut, data.size() - cut);
    EXPECT_EQ(f.hex(), whole) << "cut at " << cut;
  }
}

TEST(Fingerprint, EveryOneBitChangeAndEveryLengthChangesThePrint) {
  std::string data(64, '\0');
  std::set<std::string> prints{printOf(data)};
  for (size_t byte = 0; byte < data.size(); ++byte)
    for (int bit = 0; bit < 8; ++bit) {
      std::string changed = data;
      changed[byte] = char(changed[byte] ^ (1 << bit));
      prints.insert(printOf(changed));
    }
  for (size_t n = 0; n < data.size(); ++n) prints.insert(printOf(std::string_view(data).substr(0, n)));
  EXPECT_EQ(prints.size(), 1 + 64 * 8 + 64u);
}

TEST(Fingerprint, StringBoundariesCount) {
  Fingerprint a, b;
  a.add(std::string_view("ab"));
  a.add(std::string_view("c"));
  b.add(std::string_view("a"));
  b.add(std::string_view("bc"));
  EXPECT_NE(a.hex(), b.hex());
}

TEST(Fingerprint, WordsAndDoublesAreTheirBits) {
  Fingerprint a, b, c;
  a.addF64(0.0);
  b.addF64(-0.0);
  c.addU64(0);
  EXPECT_NE(a.hex(), b.hex());
  EXPECT_EQ(a.hex(), c.hex());
}

// Pieces of every length from 1 to 11 bytes, each followed by a word that
// then arrives out of step with the lanes: the print is the stream's, and the
// one the byte-at-a-time implementation before gave (the scene cache's keys
// did not change when the pending word began to be filled by copies).
TEST(Fingerprint, OutOfStepWordsKeepTheStreamsPrint) {
  std::string data;
  for (int i = 0; i < 300; ++i) data.push_back(char(i * 37 + 11));
  Fingerprint pieces, stream;
  std::string bytes;
  size_t at = 0;
  for (int k = 0; at < data.size(); ++k) {
    size_t n = std::min<size_t>(1 + (k * 5) % 11, data.size() - at);
    pieces.add(data.data() + at, n);
    bytes.append(data, at, n);
    at += n;
    uint64_t w = 0x0123456789abcdefull * uint64_t(k + 1);
    pieces.addU64(w);
    bytes.append(reinterpret_cast<const char *>(&w), 8);
  }
  pieces.add(std::string_view("Snow.r"));
  uint64_t six = 6;
  bytes.append(reinterpret_cast<const char *>(&six), 8);
  bytes += "Snow.r";
  stream.add(bytes.data(), bytes.size());
  EXPECT_EQ(pieces.hex(), stream.hex());
  EXPECT_EQ(pieces.hex(), "5f937fa8e1bdb8591dab2c1804b9680a");
}
