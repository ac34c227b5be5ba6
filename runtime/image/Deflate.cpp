// Deflate with short-distance matches and one dynamic-Huffman block (Deflate.h).
#include "runtime/image/Deflate.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <memory>

namespace imagin::deflate {

namespace {

// A match shorter than this costs more than its literals: filtered rows are
// mostly small values whose codes are 1-4 bits, a match's length and
// distance codes together 6-12.
constexpr size_t kMinMatch = 4;
constexpr size_t kMaxMatch = 258;
constexpr int kLitLenSymbols = 286, kDistSymbols = 30, kCodeLengthSymbols = 19;
constexpr int kEndOfBlock = 256;
constexpr int kMaxCodeBits = 15, kMaxCodeLengthBits = 7;

// RFC 1951 §3.2.5.
constexpr uint16_t kLengthBase[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                      31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr uint8_t kLengthExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr uint16_t kDistBase[30] = {1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
                                    193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
constexpr uint8_t kDistExtra[30] = {0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
// The order in which the code-length code's lengths are sent (§3.2.7).
constexpr uint8_t kCodeLengthOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};

// The length code (0-28, symbol 257 + it) of each match length 0-258.
constexpr std::array<uint8_t, kMaxMatch + 1> makeLengthCodes() {
  std::array<uint8_t, kMaxMatch + 1> code{};
  for (int c = 0; c < 29; ++c) {
    const int end = c == 28 ? 259 : kLengthBase[c + 1];   // 258 has a code of its own, 28
    for (int len = kLengthBase[c]; len < end; ++len) code[size_t(len)] = uint8_t(c);
  }
  return code;
}
constexpr std::array<uint8_t, kMaxMatch + 1> kLengthCode = makeLengthCodes();

int distanceCode(int d) {
  int c = 0;
  while (c + 1 < kDistSymbols && kDistBase[c + 1] <= d) ++c;
  return c;
}

// The bytes two positions share, up to `max`: p[k] == p[k - d] for k < length.
// (The back-reference may overlap the bytes it produces; comparing the input
// with itself is exactly what the decoder's copy reproduces.)
inline size_t matchLength(const uint8_t *p, const uint8_t *q, size_t max) {
  size_t len = 0;
  while (len + 8 <= max) {
    uint64_t a, b;
    std::memcpy(&a, p + len, 8);
    std::memcpy(&b, q + len, 8);
    if (uint64_t x = a ^ b) return len + size_t(__builtin_ctzll(x) >> 3);   // little-endian x86-64
    len += 8;
  }
  while (len < max && p[len] == q[len]) ++len;
  return len;
}

// Code lengths (at most `limit` bits, a complete prefix code) for the symbols
// of nonzero frequency: Huffman's, then, where the tree is deeper than the
// limit, the counts per length moved until Kraft's sum is one again, and the
// lengths dealt out anew, longest to the rarest. Symbols of zero frequency get
// 0. Fewer than two used symbols are padded to two, since a complete code
// needs two.
void buildLengths(const uint32_t *freq, int n, int limit, uint8_t *lengths) {
  std::fill(lengths, lengths + n, uint8_t(0));
  std::vector<int> syms;
  syms.reserve(size_t(n));
  for (int s = 0; s < n; ++s)
    if (freq[s]) syms.push_back(s);
  for (int s = 0; syms.size() < 2; ++s)
    if (!freq[s]) syms.push_back(s);   // a symbol never sent, to complete the code
  auto weight = [&](int s) { return freq[s] ? uint64_t(freq[s]) : 0; };
  std::sort(syms.begin(), syms.end(), [&](int a, int b) {
    return weight(a) != weight(b) ? weight(a) < weight(b) : a < b;
  });

  // Huffman's tree by two queues: the sorted leaves, and the merged nodes in
  // the order made (their weights never decrease).
  const int m = int(syms.size());
  std::vector<uint64_t> w(size_t(2 * m - 1));
  std::vector<int> parent(size_t(2 * m - 1), -1);
  for (int i = 0; i < m; ++i) w[size_t(i)] = weight(syms[size_t(i)]);
  int leaf = 0, merged = m, next = m;
  auto take = [&]() {
    if (leaf < m && (merged >= next || w[size_t(leaf)] <= w[size_t(merged)])) return leaf++;
    return merged++;
  };
  for (; next < 2 * m - 1; ++next) {
    int a = take(), b = take();
    w[size_t(next)] = w[size_t(a)] + w[size_t(b)];
    parent[size_t(a)] = parent[size_t(b)] = next;
  }
  std::vector<int> depth(size_t(2 * m - 1), 0);
  int count[64] = {};
  for (int i = 2 * m - 3; i >= 0; --i) depth[size_t(i)] = depth[size_t(parent[size_t(i)])] + 1;
  for (int i = 0; i < m; ++i) ++count[std::min(depth[size_t(i)], limit)];

  // Kraft's sum in units of 2^-limit: one exactly for a complete code.
  const uint64_t full = uint64_t(1) << limit;
  uint64_t kraft = 0;
  for (int l = 1; l <= limit; ++l) kraft += uint64_t(count[l]) << (limit - l);
  while (kraft > full) {   // clamping overfilled it: lengthen the longest code below the limit
    int l = limit - 1;
    while (count[l] == 0) --l;
    --count[l];
    ++count[l + 1];
    kraft -= uint64_t(1) << (limit - l - 1);
  }
  while (kraft < full) {   // underfilled: shorten a longest code (the smallest step, which fits)
    int l = limit;
    while (count[l] == 0) --l;
    --count[l];
    ++count[l - 1];
    kraft += uint64_t(1) << (limit - l);
  }
  // The rarest symbols take the longest codes.
  int i = 0;
  for (int l = limit; l >= 1; --l)
    for (int k = 0; k < count[l]; ++k) lengths[syms[size_t(i++)]] = uint8_t(l);
}

// Canonical codes of the lengths (§3.2.2), bit-reversed: deflate sends
// Huffman codes from their most significant bit, into a stream packed from
// each byte's least significant bit.
void canonicalCodes(const uint8_t *lengths, int n, uint16_t *codes) {
  int count[kMaxCodeBits + 1] = {};
  for (int s = 0; s < n; ++s) ++count[lengths[s]];
  count[0] = 0;
  uint16_t next[kMaxCodeBits + 2] = {};
  uint32_t code = 0;
  for (int l = 1; l <= kMaxCodeBits; ++l) {
    code = (code + uint32_t(count[l - 1])) << 1;
    next[l] = uint16_t(code);
  }
  for (int s = 0; s < n; ++s) {
    int l = lengths[s];
    if (!l) {
      codes[s] = 0;
      continue;
    }
    uint32_t c = next[l]++, r = 0;
    for (int k = 0; k < l; ++k) r |= ((c >> k) & 1u) << (l - 1 - k);
    codes[s] = uint16_t(r);
  }
}

// Bits packed from the least significant end. Every put stores the whole
// 64-bit accumulator and keeps only the bits of its last, partial byte, so a
// put takes up to 56 bits without a branch; the buffer needs 8 bytes of slack.
struct BitWriter {
  uint8_t *p;
  uint64_t acc = 0;
  int bits = 0;   // 0-7 between puts
  // n <= 56 bits of v, whose higher bits are zero.
  void put(uint64_t v, int n) {
    acc |= v << bits;
    bits += n;
    std::memcpy(p, &acc, 8);
    p += bits >> 3;
    acc >>= bits & ~7;
    bits &= 7;
  }
  // The partial byte, already stored, is kept (its high bits zero).
  void alignToByte() {
    if (bits) ++p;
    acc = 0;
    bits = 0;
  }
};

// A match found by the scan: where it starts, its length, and the index of
// its distance among the Distances. The bytes between matches are literals.
struct Match {
  uint32_t at;
  uint16_t length;
  uint8_t distance;
};

// Bit j of the result: bytes p[j .. j+3] equal p[j-d .. j+3-d], for j < 13,
// from one 16-byte comparison (bit j of the comparison: p[j] == p[j - d]).
inline uint32_t runStarts(const uint8_t *p, size_t d) {
  uint64_t a0, a1, b0, b1;
  std::memcpy(&a0, p, 8);
  std::memcpy(&a1, p + 8, 8);
  std::memcpy(&b0, p - d, 8);
  std::memcpy(&b1, p + 8 - d, 8);
  // A byte of x is zero where the bytes agree; fold each byte to its low bit.
  auto equalBytes = [](uint64_t x) {
    uint64_t t = x | (x >> 4);
    t |= t >> 2;
    t |= t >> 1;
    t = ~t & 0x0101010101010101ull;
    return uint32_t((t * 0x0102040810204080ull) >> 56);   // the 8 low bits, bit j from byte j
  };
  uint32_t eq = equalBytes(a0 ^ b0) | equalBytes(a1 ^ b1) << 8;
  return eq & (eq >> 1) & (eq >> 2) & (eq >> 3) & 0x1fffu;
}

} // namespace

void encode(const uint8_t *data, size_t n, const Distances &distances, bool last, std::vector<uint8_t> &out) {
  const int nd = std::clamp(distances.count, 1, kMaxDistances);
  int distCode[kMaxDistances];
  size_t minLength[kMaxDistances];
  for (int k = 0; k < nd; ++k) {
    distCode[k] = distanceCode(distances.values[k]);
    // A far distance's extra bits (up to 13) must be paid for by the bytes it
    // covers: about two bits a byte of literals saved.
    minLength[k] = kMinMatch + (kDistExtra[distCode[k]] + 1) / 2;
  }

  // The matches, and the frequencies of the symbols. Sixteen bytes at a time
  // say where a match of kMinMatch bytes could start; only there is one
  // measured, the longest over the distances taken, and the scan goes on after it.
  static_assert(kMinMatch == 4, "runStarts looks for four equal bytes");
  std::vector<Match> matches;
  uint32_t litFreq[kLitLenSymbols] = {}, distFreq[kDistSymbols] = {};
  size_t maxDistance = 0;
  for (int k = 0; k < nd; ++k) maxDistance = std::max(maxDistance, size_t(distances.values[k]));
  // Literals are counted in four tables, a byte to each in turn: runs of one
  // value (the zeros of flat regions) would otherwise wait on their own count.
  uint32_t byteFreq[4][256] = {};
  auto literals = [&](size_t from, size_t to) {
    size_t j = from;
    for (; j + 4 <= to; j += 4) {
      ++byteFreq[0][data[j]];
      ++byteFreq[1][data[j + 1]];
      ++byteFreq[2][data[j + 2]];
      ++byteFreq[3][data[j + 3]];
    }
    for (; j < to; ++j) ++byteFreq[0][data[j]];
  };
  size_t i = 0, pending = 0;   // literals from `pending` to `i` not yet counted
  while (i < n) {
    // Where the next match could start, looking at 13 positions at once.
    if (i >= maxDistance && i + 16 <= n) {
      uint32_t starts = 0;
      for (int k = 0; k < nd; ++k) starts |= runStarts(data + i, size_t(distances.values[k]));
      if (!starts) {
        i += 13;
        continue;
      }
      i += size_t(__builtin_ctz(starts));
    }
    const size_t room = std::min(kMaxMatch, n - i);
    size_t best = 0;
    int bestK = 0;
    if (room >= kMinMatch) {
      for (int k = 0; k < nd; ++k) {
        const size_t d = size_t(distances.values[k]);
        if (d > i) continue;
        size_t len = matchLength(data + i, data + i - d, room);
        if (len >= minLength[k] && len > best) best = len, bestK = k;
      }
    }
    if (best >= kMinMatch) {
      literals(pending, i);
      matches.push_back({uint32_t(i), uint16_t(best), uint8_t(bestK)});
      ++litFreq[257 + kLengthCode[best]];
      ++distFreq[distCode[bestK]];
      i += best;
      pending = i;
    } else {
      ++i;
    }
  }
  literals(pending, n);
  for (int b = 0; b < 256; ++b) litFreq[b] = byteFreq[0][b] + byteFreq[1][b] + byteFreq[2][b] + byteFreq[3][b];
  litFreq[kEndOfBlock] = 1;

  uint8_t litLen[kLitLenSymbols], distLen[kDistSymbols];
  buildLengths(litFreq, kLitLenSymbols, kMaxCodeBits, litLen);
  buildLengths(distFreq, kDistSymbols, kMaxCodeBits, distLen);
  uint16_t litCode[kLitLenSymbols], distCodes[kDistSymbols];
  canonicalCodes(litLen, kLitLenSymbols, litCode);
  canonicalCodes(distLen, kDistSymbols, distCodes);

  // The two length sequences, run-length coded with symbols 16-18 (§3.2.7);
  // runs may cross from the literal/length lengths into the distance ones.
  int hlit = kLitLenSymbols, hdist = kDistSymbols;
  while (hlit > 257 && litLen[hlit - 1] == 0) --hlit;
  while (hdist > 1 && distLen[hdist - 1] == 0) --hdist;
  uint8_t all[kLitLenSymbols + kDistSymbols];
  std::memcpy(all, litLen, size_t(hlit));
  std::memcpy(all + hlit, distLen, size_t(hdist));
  const int total = hlit + hdist;
  struct CodeLengthSymbol {
    uint8_t symbol, extra;
  };
  std::vector<CodeLengthSymbol> cl;
  uint32_t clFreq[kCodeLengthSymbols] = {};
  auto emitCl = [&](int symbol, int extra) {
    cl.push_back({uint8_t(symbol), uint8_t(extra)});
    ++clFreq[symbol];
  };
  for (int i = 0; i < total;) {
    const uint8_t v = all[i];
    int run = 1;
    while (i + run < total && all[i + run] == v) ++run;
    i += run;
    if (v == 0) {
      for (; run >= 11; run -= std::min(run, 138)) emitCl(18, std::min(run, 138) - 11);
      if (run >= 3) emitCl(17, run - 3), run = 0;
      for (; run > 0; --run) emitCl(0, 0);
    } else {
      emitCl(v, 0), --run;
      for (; run >= 3; run -= std::min(run, 6)) emitCl(16, std::min(run, 6) - 3);
      for (; run > 0; --run) emitCl(v, 0);
    }
  }
  uint8_t clLen[kCodeLengthSymbols];
  uint16_t clCode[kCodeLengthSymbols];
  buildLengths(clFreq, kCodeLengthSymbols, kMaxCodeLengthBits, clLen);
  canonicalCodes(clLen, kCodeLengthSymbols, clCode);
  int hclen = kCodeLengthSymbols;
  while (hclen > 4 && clLen[kCodeLengthOrder[hclen - 1]] == 0) --hclen;

  // At most 48 bits a token (a match of at least 4 bytes; a literal 15 bits a
  // byte), the header, the flush, and the writer's four-byte stores.
  // (Not zero-filled: a vector's resize would clear twice what is written.)
  std::unique_ptr<uint8_t[]> buffer(new uint8_t[2 * n + 1024]);
  BitWriter bw{buffer.get()};
  bw.put(last ? 1 : 0, 1);
  bw.put(2, 2);   // dynamic Huffman codes
  bw.put(uint64_t(hlit - 257), 5);
  bw.put(uint64_t(hdist - 1), 5);
  bw.put(uint64_t(hclen - 4), 4);
  for (int k = 0; k < hclen; ++k) bw.put(clLen[kCodeLengthOrder[k]], 3);
  static constexpr uint8_t kClExtraBits[3] = {2, 3, 7};
  for (const CodeLengthSymbol &s : cl) {
    bw.put(clCode[s.symbol], clLen[s.symbol]);
    if (s.symbol >= 16) bw.put(s.extra, kClExtraBits[s.symbol - 16]);
  }

  // The distances' codes with their extra bits, once per block.
  uint32_t distBits[kMaxDistances];
  int distBitCount[kMaxDistances];
  for (int k = 0; k < nd; ++k) {
    const int c = distCode[k];
    distBits[k] = distCodes[c] | uint32_t(distances.values[k] - kDistBase[c]) << distLen[c];
    distBitCount[k] = distLen[c] + kDistExtra[c];
  }
  // Literals up to each match, three codes (at most 45 bits) a put.
  auto putLiterals = [&](size_t from, size_t to) {
    size_t j = from;
    for (; j + 3 <= to; j += 3) {
      const uint8_t a = data[j], b = data[j + 1], c = data[j + 2];
      bw.put(litCode[a] | uint64_t(litCode[b]) << litLen[a] | uint64_t(litCode[c]) << (litLen[a] + litLen[b]),
             litLen[a] + litLen[b] + litLen[c]);
    }
    for (; j < to; ++j) bw.put(litCode[data[j]], litLen[data[j]]);
  };
  size_t at = 0;
  for (const Match &mt : matches) {
    putLiterals(at, mt.at);
    const int c = kLengthCode[mt.length];
    const int lengthBits = litLen[257 + c] + kLengthExtra[c];   // <= 20, and the distance's <= 28
    bw.put(litCode[257 + c] | uint64_t(mt.length - kLengthBase[c]) << litLen[257 + c] |
               uint64_t(distBits[mt.distance]) << lengthBits,
           lengthBits + distBitCount[mt.distance]);
    at = mt.at + mt.length;
  }
  putLiterals(at, n);
  bw.put(litCode[kEndOfBlock], litLen[kEndOfBlock]);
  if (!last) {
    bw.put(0, 3);   // an empty stored block, not final: aligns the stream to a byte
    bw.alignToByte();
    static constexpr uint8_t kEmptyStored[4] = {0x00, 0x00, 0xff, 0xff};
    std::memcpy(bw.p, kEmptyStored, 4);
    bw.p += 4;
  } else {
    bw.alignToByte();
  }
  out.insert(out.end(), buffer.get(), bw.p);
}

} // namespace imagin::deflate
