// PNG writing, parallel and deterministic.
//
// libpng compresses a picture on one thread at zlib's default level with
// every filter tried per row: 55 ms for a 640x480 picture on this project's
// machines, a third of a quick render's whole command. Here the rows are cut
// into strips of a fixed height; each strip is filtered and deflated on its
// own (on any of `threads` workers) into a raw deflate stream ending on a
// byte boundary, and the strips are joined, as pigz joins its blocks, into
// one zlib stream whose Adler-32 is combined from theirs. The deflate encoder
// is the project's own (Deflate.h: matches at the distance of a byte, a pixel
// and two pixels, one Huffman block a strip): on the bench scenes' pictures
// three times faster than zlib's level 1 was, for files 0.5-10% smaller. It
// cannot fail, so neither can a strip. The strip height, the filter choice
// and the encoding depend on nothing but the picture, so the file's bytes
// are the same for every thread count, and for strips encoded by the render
// workers as their rows were finished (PngStrips.h): after a 640x480 render
// that leaves about 1 ms of the writer's 4.4 ms, the rest having been done
// between tiles (which adds about 3 ms of work to the two busy cores).
#include "runtime/image/PngStrips.h"

#include "runtime/image/Image.h"

#include "runtime/image/Deflate.h"
#include "runtime/image/FilePtr.h"
#include "runtime/image/PngFilters.h"

#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace imagin {

namespace {

// 32 rows: enough data per strip that starting fresh codes and no matches
// into the strip before cost under 1% of the size, and 15 strips at 640x480
// to balance two workers.
constexpr int kStripRows = 32;

void appendBigEndian32(std::vector<unsigned char> &out, uint32_t v) {
  out.push_back((unsigned char)(v >> 24));
  out.push_back((unsigned char)(v >> 16));
  out.push_back((unsigned char)(v >> 8));
  out.push_back((unsigned char)v);
}

// One chunk: length, type, data, CRC-32 of type and data.
void appendChunk(std::vector<unsigned char> &out, const char type[4], const unsigned char *data, size_t n) {
  appendBigEndian32(out, uint32_t(n));
  size_t typeAt = out.size();
  out.insert(out.end(), type, type + 4);
  if (n) out.insert(out.end(), data, data + n);
  uLong crc = crc32(0L, out.data() + typeAt, uInt(4 + n));
  appendBigEndian32(out, uint32_t(crc));
}

struct Strip {
  std::vector<unsigned char> deflated;
  uLong adler = 1;
  size_t rawBytes = 0;
};

// Filters rows [y0, y1) and deflates them; the last strip ends the stream.
void encodeStrip(const Image &image, int bits, int y0, int y1, bool last, Strip &strip) {
  const size_t rowBytes = size_t(image.width) * 3 * size_t(bits / 8);
  const int bpp = 3 * (bits / 8);
  std::vector<unsigned char> prev(rowBytes, 0), cur(rowBytes), scratch(rowBytes);
  std::vector<unsigned char> raw((rowBytes + 1) * size_t(y1 - y0));
  if (y0 > 0) quantizePngRow(image, y0 - 1, bits, prev.data());
  unsigned char *o = raw.data();
  for (int y = y0; y < y1; ++y) {
    quantizePngRow(image, y, bits, cur.data());
    *o = (unsigned char)png::chooseFilter(cur.data(), prev.data(), rowBytes, bpp, o + 1, scratch.data());
    o += 1 + rowBytes;
    std::swap(prev, cur);
  }
  strip.rawBytes = raw.size();
  strip.adler = adler32(adler32(0L, Z_NULL, 0), raw.data(), uInt(raw.size()));

  // Matches at a byte's distance (runs), a pixel's and two pixels' (a
  // gradient's filtered bytes repeat with a period of a pixel or two). The row
  // above, tried too, made the bench scenes' pictures 2-5% larger: its
  // distance's extra bits cost more than its matches saved.
  deflate::Distances distances;
  distances.values[0] = 1;
  distances.values[1] = bpp;
  distances.values[2] = 2 * bpp;
  distances.count = 3;
  deflate::encode(raw.data(), raw.size(), distances, last, strip.deflated);
}

} // namespace

struct PngStrips::Impl {
  const Image &image;
  int width, height, bits, stripCount;
  std::vector<Strip> strips;
  std::mutex mutex;                  // guards rowDone and claimed
  std::vector<uint8_t> rowDone;      // by row: reported final
  std::vector<uint8_t> claimed;      // by strip: encoded, or being encoded
  std::atomic<int> encoded{0};

  Impl(const Image &im, int w, int h, int b)
      : image(im), width(w), height(h), bits(b == 16 ? 16 : 8),
        stripCount(h > 0 ? (h + kStripRows - 1) / kStripRows : 0), strips(size_t(stripCount)),
        rowDone(size_t(std::max(h, 0)), 0), claimed(size_t(stripCount), 0) {}

  void encode(int i) {
    const int y0 = i * kStripRows, y1 = std::min(height, y0 + kStripRows);
    encodeStrip(image, bits, y0, y1, i == stripCount - 1, strips[size_t(i)]);
    encoded.fetch_add(1, std::memory_order_relaxed);
  }

  // Under the mutex: whether strip i's rows and the row above it are final.
  bool ready(int i) const {
    const int from = std::max(0, i * kStripRows - 1), to = std::min(height, (i + 1) * kStripRows);
    for (int y = from; y < to; ++y)
      if (!rowDone[size_t(y)]) return false;
    return true;
  }
};

PngStrips::PngStrips(const Image &image, int width, int height, int bits)
    : impl_(std::make_unique<Impl>(image, width, height, bits)) {}

PngStrips::~PngStrips() = default;

int PngStrips::encodedStrips() const { return impl_->encoded.load(); }

void PngStrips::rowsFinal(int y0, int y1) {
  Impl &m = *impl_;
  y0 = std::max(y0, 0);
  y1 = std::min(y1, m.height);
  if (y0 >= y1) return;
  // The strips these rows complete: those holding them, and the one whose
  // row above is the last of them. (Marking and claiming under one lock: a
  // strip whose rows two threads finish at once is seen ready by the second.)
  std::vector<int> mine;
  {
    std::lock_guard<std::mutex> lock(m.mutex);
    for (int y = y0; y < y1; ++y) m.rowDone[size_t(y)] = 1;
    const int last = std::min(m.stripCount - 1, y1 / kStripRows);
    for (int i = y0 / kStripRows; i <= last; ++i)
      if (!m.claimed[size_t(i)] && m.ready(i)) {
        m.claimed[size_t(i)] = 1;
        mine.push_back(i);
      }
  }
  for (int i : mine) m.encode(i);
}

bool PngStrips::write(const std::string &path, std::string &error, int threads) {
  Impl &m = *impl_;
  const Image &image = m.image;
  const int w = m.width, h = m.height, bits = m.bits;
  if (w <= 0 || h <= 0) {
    error = "cannot write '" + path + "': the picture is empty";
    return false;
  }
  if (image.width != w || image.height != h) {
    error = "cannot write '" + path + "': the picture is not of the size its strips were set up for";
    return false;
  }
  // What the render did not encode: every row is final now.
  std::vector<int> left;
  for (int i = 0; i < m.stripCount; ++i)
    if (!m.claimed[size_t(i)]) left.push_back(i);
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t k; (k = next.fetch_add(1)) < left.size();) m.encode(left[k]);
  };
  const int workers = std::clamp(threads, 1, std::max<int>(1, int(left.size())));
  {
    std::vector<std::thread> pool;
    for (int t = 1; t < workers; ++t) pool.emplace_back(work);
    work();
    for (std::thread &t : pool) t.join();
  }
  const std::vector<Strip> &strips = m.strips;

  size_t total = 64;
  for (const Strip &s : strips) total += s.deflated.size() + 12;
  std::vector<unsigned char> out;
  out.reserve(total);
  static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  out.insert(out.end(), signature, signature + 8);
  std::vector<unsigned char> header;
  appendBigEndian32(header, uint32_t(w));
  appendBigEndian32(header, uint32_t(h));
  header.insert(header.end(), {(unsigned char)bits, 2 /* RGB */, 0, 0, 0 /* not interlaced */});
  appendChunk(out, "IHDR", header.data(), header.size());

  // The zlib header: deflate, 32 KiB window, the "fastest" level (FLEVEL is
  // informative only); (CMF*256+FLG) % 31 == 0.
  const unsigned char zlibHeader[2] = {0x78, 0x01};
  appendChunk(out, "IDAT", zlibHeader, 2);
  uLong adler = 0;
  for (size_t i = 0; i < strips.size(); ++i) {
    const Strip &s = strips[i];
    adler = i == 0 ? s.adler : adler32_combine(adler, s.adler, z_off_t(s.rawBytes));
    appendChunk(out, "IDAT", s.deflated.data(), s.deflated.size());
  }
  std::vector<unsigned char> trailer;
  appendBigEndian32(trailer, uint32_t(adler));
  appendChunk(out, "IDAT", trailer.data(), trailer.size());
  appendChunk(out, "IEND", nullptr, 0);

  FilePtr f(std::fopen(path.c_str(), "wb"));
  if (!f) {
    error = "cannot write '" + path + "': " + std::strerror(errno);
    return false;
  }
  if (std::fwrite(out.data(), 1, out.size(), f.get()) != out.size() || std::fflush(f.get()) != 0) {
    error = "cannot write '" + path + "': " + std::strerror(errno);
    return false;
  }
  return true;
}

bool writePng(const Image &image, const std::string &path, int requestedBits, std::string &error,
              int threads) {
  return PngStrips(image, image.width, image.height, requestedBits).write(path, error, threads);
}

} // namespace imagin
