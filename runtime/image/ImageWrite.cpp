// Quantisation and atomic writing.
#include "runtime/image/Image.h"
#include "runtime/image/PngStrips.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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
    return;
  }
  // The row's channels as one array of doubles, eight at a time: quantize()'s
  // operations in SSE2 (maxpd(v, 0) is `v > 0 ? v : 0`, NaN included, and
  // minpd(c, 1) is `c < 1 ? c : 1`; the conversion truncates), so the bytes are
  // the scalar loop's. It was a fifth of writing a picture.
  static_assert(sizeof(Color) == 3 * sizeof(double), "a row of colours is an array of doubles");
  const double *v = reinterpret_cast<const double *>(row);
  const size_t count = 3 * n;
  size_t i = 0;
#if defined(__SSE2__)
  const __m128d zero = _mm_setzero_pd(), one = _mm_set1_pd(1.0), levels = _mm_set1_pd(255.0), half = _mm_set1_pd(0.5);
  auto two = [&](size_t at) {
    __m128d c = _mm_min_pd(_mm_max_pd(_mm_loadu_pd(v + at), zero), one);
    return _mm_cvttpd_epi32(_mm_add_pd(_mm_mul_pd(c, levels), half));   // two int32 in the low half
  };
  for (; i + 8 <= count; i += 8) {
    __m128i a = _mm_unpacklo_epi64(two(i), two(i + 2)), b = _mm_unpacklo_epi64(two(i + 4), two(i + 6));
    __m128i bytes = _mm_packus_epi16(_mm_packs_epi32(a, b), _mm_setzero_si128());   // 0..255 each
    _mm_storel_epi64(reinterpret_cast<__m128i *>(o + i), bytes);
  }
#endif
  for (; i < count; ++i) o[i] = (unsigned char)quantize(v[i], 8);
}

static bool isBmpPath(const std::string &path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char &c : ext) c = char(std::tolower(unsigned(c)));
  return ext == ".bmp";
}

bool checkPicturePath(const std::string &path, std::string &error) {
  struct stat st;
  if ((!path.empty() && path.back() == '/') || (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))) {
    error = "cannot write '" + path + "': it is a directory";
    return false;
  }
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash) || dot + 1 == path.size()) return true;
  std::string ext = path.substr(dot);
  for (char &c : ext) c = char(std::tolower(unsigned(c)));
  if (ext == ".png" || ext == ".bmp") return true;
  error = "cannot write '" + path + "': a picture is .png or .bmp, not " + path.substr(dot) +
          "; a video (.mp4, .mkv, .webm) is rendered from an animation (--frames N)";
  return false;
}

namespace {

// The writers name the file they failed on, here the temporary one: the
// message names the user's instead.
void nameTheTarget(std::string &error, const std::string &tmp, const std::string &path) {
  for (size_t at = error.find(tmp); at != std::string::npos; at = error.find(tmp, at + path.size()))
    error.replace(at, tmp.size(), path);
}

// Writes through `writeTo` to a temporary file beside `path`, then renames it
// over `path`: a reader never sees half a picture, and a failure leaves
// whatever was there.
template <class WriteTo> bool writeAtomically(const std::string &path, std::string &error, WriteTo writeTo) {
  // The temporary name keeps the picture's extension first so that it matches
  // the repository's ignore pattern (*.png.tmp*).
  std::string tmp = path + ".tmp" + std::to_string(getpid());
  if (!writeTo(tmp)) {
    std::remove(tmp.c_str());
    nameTheTarget(error, tmp, path);
    return false;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    error = "cannot write '" + path + "': " + std::strerror(errno);
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

} // namespace

bool writeImage(const Image &image, const std::string &path, int pngBits, std::string &error,
                int threads) {
  return writeAtomically(path, error, [&](const std::string &tmp) {
    return isBmpPath(path) ? writeBmp(image, tmp, error) : writePng(image, tmp, pngBits, error, threads);
  });
}

bool isPngPath(const std::string &path) { return !isBmpPath(path); }

bool writePngStrips(PngStrips &strips, const std::string &path, std::string &error, int threads) {
  return writeAtomically(path, error, [&](const std::string &tmp) { return strips.write(tmp, error, threads); });
}

} // namespace imagin
