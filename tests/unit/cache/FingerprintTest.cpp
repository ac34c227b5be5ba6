// The fingerprint behind cache keys: equal for equal bytes however they are
// fed, different for (nearly) any difference, including where one string
// ends and the next begins.
#include "runtime/math/Fingerprint.h"

#include <gtest/gtest.h>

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
