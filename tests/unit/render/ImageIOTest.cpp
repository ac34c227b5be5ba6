// Pictures written and read back: PNG 8 and 16 bits, BMP 24 bits, atomic
// writing, quantisation without transfer curve.
#include "runtime/image/Image.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <vector>
#include <unistd.h>

using namespace imagin;

namespace {

std::string tempPath(const std::string &name) {
  return (std::filesystem::temp_directory_path() / ("imagin_render_test_" + std::to_string(getpid()) + "_" + name)).string();
}

Image pattern(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.at(x, y) = {x / double(w - 1), y / double(h - 1), ((x + y) % 3) / 2.0};
  img.at(0, 0) = {1.5, -0.2, NAN};   // clamped, and NaN gives 0
  return img;
}

} // namespace

TEST(ImageIO, QuantizeHasNoTransferCurve) {
  EXPECT_EQ(quantize(0.5, 8), 128);
  EXPECT_EQ(quantize(0.5, 16), 32768);
  EXPECT_EQ(quantize(1.2, 8), 255);
  EXPECT_EQ(quantize(-1, 8), 0);
  EXPECT_EQ(quantize(NAN, 8), 0);
}

// The writer's row quantisation (eight channels at a time in SSE2) gives
// quantize()'s bytes: for NaN, infinities, signed zeros, values outside
// [0, 1], and values on either side of every rounding boundary, at every
// position of the vector loop and its scalar tail.
TEST(ImageIO, RowQuantisationIsQuantizes) {
  std::vector<double> values = {NAN, -NAN, INFINITY, -INFINITY, 0.0, -0.0, 1.0, -1e-300, 1e-300, 2.0, -3.0,
                                std::nextafter(1.0, 0.0), std::nextafter(1.0, 2.0)};
  for (int level = 0; level < 255; ++level) {
    double edge = (level + 0.5) / 255.0;
    values.push_back(std::nextafter(edge, 0.0));
    values.push_back(edge);
    values.push_back(std::nextafter(edge, 1.0));
  }
  for (int width : {1, 2, 3, 5, 11, 301}) {
    Image img(width, 1);
    std::vector<unsigned char> row(size_t(width) * 3);
    for (size_t start = 0; start < values.size(); start += size_t(width) * 3) {
      for (int x = 0; x < width; ++x)
        for (int k = 0; k < 3; ++k) img.at(x, 0)[k] = values[(start + size_t(x) * 3 + size_t(k)) % values.size()];
      quantizePngRow(img, 0, 8, row.data());
      for (int x = 0; x < width; ++x)
        for (int k = 0; k < 3; ++k)
          ASSERT_EQ(row[size_t(x) * 3 + size_t(k)], quantize(img.at(x, 0)[k], 8))
              << "value " << img.at(x, 0)[k] << " at channel " << x * 3 + k << " of " << width * 3;
    }
  }
}

TEST(ImageIO, PngRoundTrip8And16) {
  Image img = pattern(37, 21);
  for (int bits : {8, 16}) {
    std::string path = tempPath("rt" + std::to_string(bits) + ".png");
    std::string error;
    ASSERT_TRUE(writeImage(img, path, bits, error)) << error;
    Image back;
    int fileBits = 0;
    ASSERT_TRUE(readPng(path, back, error, &fileBits)) << error;
    EXPECT_EQ(fileBits, bits);
    ASSERT_EQ(back.width, 37);
    ASSERT_EQ(back.height, 21);
    double levels = (1 << bits) - 1;
    for (int y = 0; y < 21; ++y)
      for (int x = 0; x < 37; ++x)
        for (int k = 0; k < 3; ++k)
          EXPECT_EQ(back.at(x, y)[k], quantize(img.at(x, y)[k], bits) / levels);
    std::remove(path.c_str());
  }
}

TEST(ImageIO, BmpRoundTrip) {
  Image img = pattern(13, 7);   // odd width: rows need padding
  std::string path = tempPath("rt.bmp");
  std::string error;
  ASSERT_TRUE(writeImage(img, path, 8, error)) << error;
  Image back;
  ASSERT_TRUE(readImage(path, back, error)) << error;
  ASSERT_EQ(back.width, 13);
  ASSERT_EQ(back.height, 7);
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 13; ++x)
      for (int k = 0; k < 3; ++k) EXPECT_EQ(back.at(x, y)[k], quantize(img.at(x, y)[k], 8) / 255.0);
  std::remove(path.c_str());
}

TEST(ImageIO, FailedWriteLeavesNoFileAndReportsIt) {
  std::string error;
  EXPECT_FALSE(writeImage(pattern(4, 4), "/nonexistent-dir/x.png", 8, error));
  EXPECT_NE(error.find("/nonexistent-dir"), std::string::npos);
}

TEST(ImageIO, CorruptFilesAreErrors) {
  std::string path = tempPath("bad.png");
  FILE *f = std::fopen(path.c_str(), "wb");
  std::fputs("\x89PNG\r\n\x1a\n garbage", f);
  std::fclose(f);
  Image img;
  std::string error;
  EXPECT_FALSE(readImage(path, img, error));
  EXPECT_FALSE(error.empty());
  std::remove(path.c_str());
}

namespace {

std::string fileBytes(const std::string &path) {
  FILE *f = std::fopen(path.c_str(), "rb");
  std::string bytes;
  if (!f) return bytes;
  char buf[65536];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) bytes.append(buf, n);
  std::fclose(f);
  return bytes;
}

// Smooth regions (where the filters matter), hard edges and pseudo-random
// noise (where none helps), so that every filter type is chosen somewhere.
Image mixedPicture(int w, int h) {
  Image img(w, h);
  uint32_t state = 12345;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      state = state * 1664525u + 1013904223u;
      double noise = (state >> 8) / double(1 << 24);
      if (y < h / 3) img.at(x, y) = {x / double(w), y / double(h), 0.5};
      else if (y < 2 * h / 3) img.at(x, y) = {noise, 1 - noise, (x / 7 + y / 5) % 2 ? 0.9 : 0.1};
      else img.at(x, y) = {(x + y) % 17 / 16.0, noise * 0.1 + 0.4, x % 3 == 0 ? 1.0 : 0.0};
    }
  return img;
}

// Walks the chunks of a PNG file, checking each CRC, and inflates the joined
// IDAT data as one zlib stream, which checks its Adler-32 (libpng stops
// reading once it has every row, so it does not). Returns the inflated size,
// or -1 with `why` set.
long inflatedIdatSize(const std::string &bytes, std::string &why) {
  if (bytes.size() < 8 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return why = "signature", -1;
  std::string idat;
  bool ended = false;
  for (size_t i = 8; i + 12 <= bytes.size();) {
    auto u32 = [&](size_t at) {
      return uint32_t((unsigned char)bytes[at]) << 24 | uint32_t((unsigned char)bytes[at + 1]) << 16 |
             uint32_t((unsigned char)bytes[at + 2]) << 8 | uint32_t((unsigned char)bytes[at + 3]);
    };
    uint32_t n = u32(i);
    if (i + 12 + n > bytes.size()) return why = "truncated chunk", -1;
    std::string type = bytes.substr(i + 4, 4);
    uLong crc = crc32(0L, reinterpret_cast<const Bytef *>(bytes.data() + i + 4), uInt(4 + n));
    if (crc != u32(i + 8 + n)) return why = "bad CRC in " + type, -1;
    if (type == "IDAT") idat += bytes.substr(i + 8, n);
    if (type == "IEND") ended = true;
    i += 12 + n;
  }
  if (!ended) return why = "no IEND", -1;
  std::vector<unsigned char> out(1 << 24);
  uLongf outSize = uLongf(out.size());
  int rc = uncompress(out.data(), &outSize, reinterpret_cast<const Bytef *>(idat.data()), uLong(idat.size()));
  if (rc != Z_OK) return why = "zlib stream: error " + std::to_string(rc), -1;
  return long(outSize);
}

} // namespace

// The PNG writer compresses strips of rows on several threads; what it
// writes must be a well-formed zlib stream in CRC-checked chunks, and decode
// through libpng to the quantised picture, for heights that are and are
// not a multiple of the strip height, one row, and one pixel.
TEST(ImageIO, ParallelPngDecodesToThePicture) {
  for (auto [w, h] : {std::pair{1, 1}, {3, 1}, {50, 32}, {71, 101}, {640, 97}}) {
    Image img = mixedPicture(w, h);
    for (int bits : {8, 16}) {
      std::string path = tempPath("par" + std::to_string(w) + "x" + std::to_string(h) + ".png");
      std::string error;
      ASSERT_TRUE(writeImage(img, path, bits, error, 3)) << error;
      std::string why;
      EXPECT_EQ(inflatedIdatSize(fileBytes(path), why), long(h) * (1 + long(w) * 3 * (bits / 8))) << why;
      Image back;
      int fileBits = 0;
      ASSERT_TRUE(readPng(path, back, error, &fileBits)) << w << "x" << h << ": " << error;
      EXPECT_EQ(fileBits, bits);
      ASSERT_EQ(back.width, w);
      ASSERT_EQ(back.height, h);
      const double levels = (1 << bits) - 1;
      int wrong = 0;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          for (int k = 0; k < 3; ++k) wrong += back.at(x, y)[k] != quantize(img.at(x, y)[k], bits) / levels;
      EXPECT_EQ(wrong, 0) << w << "x" << h << " at " << bits << " bits";
      std::remove(path.c_str());
    }
  }
}

// The file's bytes depend on the picture only: golden-file comparisons and
// `cmp` of two renders stay meaningful whatever --threads was.
TEST(ImageIO, PngBytesDoNotDependOnThreadCount) {
  Image img = mixedPicture(200, 150);
  std::string reference;
  for (int threads : {1, 2, 3, 8}) {
    std::string path = tempPath("threads" + std::to_string(threads) + ".png");
    std::string error;
    ASSERT_TRUE(writeImage(img, path, 8, error, threads)) << error;
    std::string bytes = fileBytes(path);
    std::remove(path.c_str());
    ASSERT_FALSE(bytes.empty());
    if (reference.empty()) reference = bytes;
    else EXPECT_EQ(bytes, reference) << threads << " threads";
  }
}

// Filtering and deflate do compress: a smooth gradient takes a small
// fraction of its raw size.
TEST(ImageIO, PngCompressesSmoothPictures) {
  Image img(256, 256);
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) img.at(x, y) = {x / 255.0, y / 255.0, (x + y) / 510.0};
  std::string path = tempPath("gradient.png");
  std::string error;
  ASSERT_TRUE(writeImage(img, path, 8, error, 2)) << error;
  size_t size = fileBytes(path).size();
  std::remove(path.c_str());
  EXPECT_LT(size, 256u * 256u * 3u / 20u);
}
