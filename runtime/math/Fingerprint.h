// A 128-bit fingerprint of bytes, for cache keys that must be cheap to
// compute on every run: --jit's scene cache fingerprints a whole evaluated
// scene (9 million values at 10^5 objects), where SHA-256 would cost a
// hundred milliseconds. Two independent 64-bit lanes, each word mixed in by
// multiplication and rotation, finished with splitmix64's mixer: good
// against accidental collisions, not against an adversary (who could write
// into the cache directory anyway).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace imagin {

class Fingerprint {
public:
  void add(const void *data, size_t n);
  void add(std::string_view s) {   // length-prefixed, so ("ab","c") != ("a","bc")
    addU64(s.size());
    add(s.data(), s.size());
  }
  void addU64(uint64_t v) {
    if (pendingCount_ == 0) {   // the common case: whole words
      length_ += 8;
      word(v);
    } else {
      add(&v, sizeof v);
    }
  }
  void addF64(double v) {
    uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    addU64(bits);
  }
  // 32 hexadecimal digits.
  std::string hex() const;

private:
  void word(uint64_t w) {
    // Alternate lanes; each lane has its own constants so they stay independent.
    if (lane_) b_ = rotl((b_ ^ w) * 0xc2b2ae3d27d4eb4full, 29) * 0x165667b19e3779f9ull;
    else a_ = rotl((a_ ^ w) * 0x9e3779b185ebca87ull, 31) * 0x27d4eb2f165667c5ull;
    lane_ = !lane_;
  }
  static uint64_t rotl(uint64_t x, int r) { return (x << r) | (x >> (64 - r)); }
  uint64_t a_ = 0x243f6a8885a308d3ull, b_ = 0x13198a2e03707344ull;
  uint64_t length_ = 0;
  unsigned char pending_[8] = {};
  unsigned pendingCount_ = 0;
  bool lane_ = false;
};

} // namespace imagin
