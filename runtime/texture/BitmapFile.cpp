// Reading a bitmap file and choosing its decoder by signature (BitmapImage.h).
#include "runtime/texture/BitmapImage.h"

#include "runtime/image/FilePtr.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace imagin {

namespace {

// A file larger than this cannot be a picture we accept (kMaxBitmapPixels at
// 16-bit RGBA is 512 MiB; uncompressed BMP is smaller still).
constexpr long long kMaxFileBytes = 1LL << 30;

bool readWholeFile(const std::string &path, std::vector<uint8_t> &bytes, std::string &error) {
  FilePtr f(std::fopen(path.c_str(), "rb"));
  if (!f) {
    error = std::strerror(errno);
    return false;
  }
  if (std::fseek(f.get(), 0, SEEK_END) != 0) {
    error = "cannot seek (not a regular file)";
    return false;
  }
  long long size = std::ftell(f.get());
  if (size < 0 || std::fseek(f.get(), 0, SEEK_SET) != 0) {
    error = "cannot tell its size (not a regular file)";
    return false;
  }
  if (size > kMaxFileBytes) {
    error = "the file is larger than 1 GiB";
    return false;
  }
  bytes.resize(size_t(size));
  if (size > 0 && std::fread(bytes.data(), 1, bytes.size(), f.get()) != bytes.size()) {
    error = "read error";
    return false;
  }
  return true;
}

} // namespace

bool decodeBitmapBytes(const std::vector<uint8_t> &bytes, BitmapImage &out, std::string &error) {
  static const uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPng, 8) == 0) return decodePng(bytes, out, error);
  if (bytes.size() >= 2 && bytes[0] == 'B' && bytes[1] == 'M') return decodeBmp(bytes, out, error);
  error = bytes.empty() ? "the file is empty" : "not a PNG or BMP picture";
  return false;
}

bool decodeBitmapFile(const std::string &path, BitmapImage &out, std::string &error) {
  std::vector<uint8_t> bytes;
  if (!readWholeFile(path, bytes, error)) return false;
  return decodeBitmapBytes(bytes, out, error);
}

} // namespace imagin
