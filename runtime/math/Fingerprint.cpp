// Fingerprint (Fingerprint.h).
#include "runtime/math/Fingerprint.h"

#include "runtime/math/Hash.h"

#include <cstdio>

namespace imagin {

void Fingerprint::add(const void *data, size_t n) {
  const unsigned char *p = static_cast<const unsigned char *>(data);
  length_ += n;
  while (n > 0 && pendingCount_ > 0) {
    pending_[pendingCount_++] = *p++;
    --n;
    if (pendingCount_ == 8) {
      uint64_t w;
      std::memcpy(&w, pending_, 8);
      word(w);
      pendingCount_ = 0;
    }
  }
  for (; n >= 8; n -= 8, p += 8) {
    uint64_t w;
    std::memcpy(&w, p, 8);
    word(w);
  }
  while (n-- > 0) pending_[pendingCount_++] = *p++;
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
