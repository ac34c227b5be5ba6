// Quantisation and atomic writing.
#include "runtime/image/Image.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <unistd.h>

namespace imagin {

uint16_t quantize(double v, int bits) {
  double levels = double((1u << bits) - 1);
  if (!(v > 0)) return 0;   // also NaN
  if (v >= 1) return uint16_t(levels);
  return uint16_t(std::floor(v * levels + 0.5));
}

void quantizePngRow(const Image &image, int y, int bits, unsigned char *o) {
  for (int x = 0; x < image.width; ++x) {
    const Color &c = image.at(x, y);
    for (int k = 0; k < 3; ++k) {
      uint16_t q = quantize(c[k], bits);
      if (bits == 16) *o++ = (unsigned char)(q >> 8);
      *o++ = (unsigned char)(q & 0xff);
    }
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
