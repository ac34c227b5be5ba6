// A picture in linear floating-point RGB, and its quantisation.
#pragma once

#include "runtime/math/Vec3.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace imagin {

struct Image {
  int width = 0, height = 0;
  std::vector<Color> pixels;   // row-major, top row first
  Image() = default;
  Image(int w, int h) : width(w), height(h), pixels(size_t(w) * size_t(h)) {}
  Color &at(int x, int y) { return pixels[size_t(y) * width + x]; }
  const Color &at(int x, int y) const { return pixels[size_t(y) * width + x]; }
};

// Clamped to [0, 1] and rounded to the nearest of 2^bits - 1 levels, no
// transfer curve (NOTES.md); NaN gives 0. (The clamped value times the levels
// plus a half is never negative: truncation is the floor.)
inline uint16_t quantize(double v, int bits) {
  const double levels = double((1u << bits) - 1);
  const double clamped = v > 0 ? (v < 1 ? v : 1.0) : 0.0;   // NaN: 0
  return uint16_t(clamped * levels + 0.5);
}

// Row y quantised as PNG stores it: RGB, 8 bits or 16 bits big-endian a
// sample, width * 3 * bits / 8 bytes (the picture writer and the tiles of a
// split render, whose merge must equal the whole picture).
void quantizePngRow(const Image &image, int y, int bits, unsigned char *out);

// What a picture shows of a channel value before quantize() rounds it: clamped
// to [0, 1], not a number as 0. The samplers judge errors and contrasts on it
// (what is not displayed need not converge).
inline double displayedValue(double v) { return std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0; }

// Writes PNG (8 or 16 bits a channel) or BMP (24 bits), chosen by the file's
// extension (.bmp, else PNG), to a temporary file beside the target that is
// then renamed over it, so a reader never sees half a picture. A PNG is
// compressed on up to `threads` threads; its bytes do not depend on how many.
bool writeImage(const Image &image, const std::string &path, int pngBits, std::string &error,
                int threads = 1);

// Whether `path` can name a picture, checked before a render spends its time:
// not a directory, and an extension of .png or .bmp (any case) or none (PNG).
// False with a message in `error` ("cannot write 'x.jpg': ...") otherwise.
bool checkPicturePath(const std::string &path, std::string &error);

bool writePng(const Image &image, const std::string &path, int bits, std::string &error, int threads = 1);
bool writeBmp(const Image &image, const std::string &path, std::string &error);

// Reading back (tests, and bitmap textures later). Values in [0, 1]; `bits`
// receives the file's depth a channel when not null.
bool readPng(const std::string &path, Image &image, std::string &error, int *bits = nullptr);
bool readBmp(const std::string &path, Image &image, std::string &error);
bool readImage(const std::string &path, Image &image, std::string &error);

} // namespace imagin
