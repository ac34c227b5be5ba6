// Fingerprint (Fingerprint.h).
#include "runtime/math/Fingerprint.h"

#include "runtime/math/Hash.h"

#include <cstdio>

namespace imagin {

void Fingerprint::add(const void *data, size_t n) {
  const unsigned char *p = static_cast<const unsigned char *>(data);
  length_ += n;
  // A partial word waiting: filled by one copy, not byte by byte. (After a
  // string whose length is not a multiple of 8 every later word arrives out
  // of step, and a byte loop there was most of a module's fingerprint.)
  if (pendingCount_ > 0) {
    const size_t take = n < 8 - pendingCount_ ? n : 8 - pendingCount_;
    std::memcpy(pending_ + pendingCount_, p, take);
    pendingCount_ += unsigned(take);
    p += take;
    n -= take;
    if (pendingCount_ < 8) return;
    uint64_t w;
    std::memcpy(&w, pending_, 8);
    word(w);
    pendingCount_ = 0;
  }
  for (; n >= 8; n -= 8, p += 8) {
    uint64_t w;
    std::memcpy(&w, p, 8);
    word(w);
  }
  if (n > 0) {
    std::memcpy(pending_, p, n);
    pendingCount_ = unsigned(n);
  }
}

std::string Fingerprint::hex() const {
  Fingerprint f = *this;
  if (f.pendingCount_ > 0) {
    unsigned char last[8] = {};
    std::memcpy(last, f.pending_, f.pendingCount_);
    uint64_t w;
    std::memcpy(&w, last, 8);
    f.word(w);
  }
  uint64_t a = mix64(f.a_ ^ f.length_), b = mix64(f.b_ ^ rotl(a, 17) ^ f.length_ * 0x9e3779b97f4a7c15ull);
  a = mix64(a ^ b);
  char text[33];
  std::snprintf(text, sizeof text, "%016llx%016llx", (unsigned long long)a, (unsigned long long)b);
  return text;
}

} // namespace imagin
