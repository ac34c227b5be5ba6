// Quantisation and atomic writing.
#include "runtime/image/Image.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <unistd.h>

namespace imagin {

void quantizePngRow(const Image &image, int y, int bits, unsigned char *o) {
  // One loop a depth, quantize() inlined (it was a call a channel: 0.8% of a
  // one-sample render).
  const Color *row = &image.at(0, y);
  const size_t n = size_t(image.width);
  if (bits == 16) {
    for (size_t x = 0; x < n; ++x)
      for (int k = 0; k < 3; ++k) {
        const uint16_t q = quantize(row[x][k], 16);
        *o++ = (unsigned char)(q >> 8);
        *o++ = (unsigned char)(q & 0xff);
      }
  } else {
    for (size_t x = 0; x < n; ++x)
      for (int k = 0; k < 3; ++k) *o++ = (unsigned char)quantize(row[x][k], 8);
  }
}

static bool isBmpPath(const std::string &path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char &c : ext) c = char(std::tolower(unsigned(c)));
  return ext == ".bmp";
}

bool writeImage(const Image &image, const std::string &path, int pngBits, std::string &error,
                int threads) {
  // The temporary name keeps the picture's extension first so that it matches
  // the repository's ignore pattern (*.png.tmp*).
  std::string tmp = path + ".tmp" + std::to_string(getpid());
  bool ok = isBmpPath(path) ? writeBmp(image, tmp, error) : writePng(image, tmp, pngBits, error, threads);
  if (!ok) {
    std::remove(tmp.c_str());
    return false;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    error = "cannot write '" + path + "': " + std::strerror(errno);
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

} // namespace imagin
