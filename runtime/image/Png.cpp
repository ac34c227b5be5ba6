// PNG reading through libpng (writing: PngWrite.cpp).
#include "runtime/image/Image.h"

#include "runtime/image/FilePtr.h"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>

namespace imagin {

bool readPng(const std::string &path, Image &image, std::string &error, int *bitsOut) {
  FilePtr f(std::fopen(path.c_str(), "rb"));
  if (!f) {
    error = "cannot read '" + path + "': " + std::strerror(errno);
    return false;
  }
  unsigned char sig[8];
  if (std::fread(sig, 1, 8, f.get()) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
    error = "'" + path + "' is not a PNG file";
    return false;
  }
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    error = "cannot read '" + path + "': out of memory";
    return false;
  }
  // Declared before setjmp: a longjmp must not skip their construction.
  std::vector<unsigned char> data;
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    error = "'" + path + "' is a truncated or corrupt PNG file";
    return false;
  }
  png_init_io(png, f.get());
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  int depth = png_get_bit_depth(png, info);
  int type = png_get_color_type(png, info);
  // Bounded allocation on hostile headers.
  if (w == 0 || h == 0 || uint64_t(w) * h > (uint64_t(1) << 28)) {
    png_destroy_read_struct(&png, &info, nullptr);
    error = "'" + path + "' has unsupported dimensions";
    return false;
  }
  if (bitsOut) *bitsOut = depth;
  // Normalise every variant to RGB, 8 or 16 bits, no alpha.
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  png_set_strip_alpha(png);
  if (depth == 16) png_set_swap(png);   // little-endian 16-bit samples in memory
  png_read_update_info(png, info);
  int outDepth = png_get_bit_depth(png, info);
  size_t rowBytes = png_get_rowbytes(png, info);
  data.resize(rowBytes * h);
  rows.resize(h);
  for (png_uint_32 y = 0; y < h; ++y) rows[y] = data.data() + y * rowBytes;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  image = Image(int(w), int(h));
  for (png_uint_32 y = 0; y < h; ++y) {
    const unsigned char *r = rows[y];
    for (png_uint_32 x = 0; x < w; ++x) {
      Color c;
      for (int k = 0; k < 3; ++k) {
        if (outDepth == 16) {
          uint16_t v = uint16_t(r[(x * 3 + k) * 2] | (r[(x * 3 + k) * 2 + 1] << 8));
          c[k] = v / 65535.0;
        } else {
          c[k] = r[x * 3 + k] / 255.0;
        }
      }
      image.at(int(x), int(y)) = c;
    }
  }
  return true;
}

bool readImage(const std::string &path, Image &image, std::string &error) {
  FilePtr f(std::fopen(path.c_str(), "rb"));
  if (!f) {
    error = "cannot read '" + path + "': " + std::strerror(errno);
    return false;
  }
  unsigned char head[2] = {0, 0};
  size_t n = std::fread(head, 1, 2, f.get());
  f.reset();
  if (n == 2 && head[0] == 'B' && head[1] == 'M') return readBmp(path, image, error);
  return readPng(path, image, error);
}

} // namespace imagin
