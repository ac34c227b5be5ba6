// Tile geometry: `--tile I/N` parsing, the grid, pixel bounds, the placement
// text recorded in tile files, cropping.
#include "runtime/video/Tiles.h"

#include <cmath>
#include <cstdio>

namespace imagin {

namespace {

// Digits only, value <= limit; advances `pos`.
bool readNumber(const std::string &s, size_t &pos, int64_t limit, int64_t &value) {
  size_t start = pos;
  int64_t v = 0;
  while (pos < s.size() && s[pos] >= '0' && s[pos] <= '9') {
    v = v * 10 + (s[pos] - '0');
    if (v > limit) return false;
    ++pos;
  }
  if (pos == start) return false;
  value = v;
  return true;
}

bool expect(const std::string &s, size_t &pos, char c) {
  if (pos < s.size() && s[pos] == c) {
    ++pos;
    return true;
  }
  return false;
}

} // namespace

std::optional<TileSpec> parseTileSpec(const std::string &text, std::string &error) {
  size_t pos = 0;
  int64_t i = 0, n = 0;
  if (!readNumber(text, pos, kMaxTileCount, i) || !expect(text, pos, '/') ||
      !readNumber(text, pos, kMaxTileCount, n) || pos != text.size()) {
    error = "--tile '" + text + "': expected I/N (tile I of N, numbered from 0, N at most " +
            std::to_string(kMaxTileCount) + ")";
    return std::nullopt;
  }
  if (n < 1) {
    error = "--tile '" + text + "': the tile count must be at least 1";
    return std::nullopt;
  }
  if (i >= n) {
    error = "--tile '" + text + "': " + std::to_string(n) + " tiles are numbered 0 to " +
            std::to_string(n - 1);
    return std::nullopt;
  }
  return TileSpec{int(i), int(n)};
}

std::optional<TileGrid> chooseTileGrid(int count, int width, int height, std::string &error) {
  if (count < 1 || count > kMaxTileCount || width < 1 || height < 1 ||
      width > kMaxPictureSide || height > kMaxPictureSide) {
    error = "cannot split a " + std::to_string(width) + "x" + std::to_string(height) +
            " picture into " + std::to_string(count) + " tiles";
    return std::nullopt;
  }
  std::optional<TileGrid> best;
  double bestScore = 0;
  for (int columns = 1; columns <= count; ++columns) {
    if (count % columns != 0) continue;
    int rows = count / columns;
    if (columns > width || rows > height) continue;   // some tile would be empty
    double aspect = (double(width) / columns) / (double(height) / rows);
    double score = std::fabs(std::log(aspect));
    // Fewer columns win ties: rows of a tile stay long and contiguous.
    if (!best || score < bestScore - 1e-12) {
      best = TileGrid{columns, rows};
      bestScore = score;
    }
  }
  if (!best)
    error = "cannot split a " + std::to_string(width) + "x" + std::to_string(height) +
            " picture into " + std::to_string(count) +
            " tiles of at least one pixel (no grid of " + std::to_string(count) + " fits)";
  return best;
}

std::optional<TileBounds> tileRect(const TileSpec &spec, int width, int height,
                                 std::string &error) {
  if (spec.count < 1 || spec.index < 0 || spec.index >= spec.count) {
    error = "tile " + std::to_string(spec.index) + "/" + std::to_string(spec.count) +
            " does not exist";
    return std::nullopt;
  }
  auto grid = chooseTileGrid(spec.count, width, height, error);
  if (!grid) return std::nullopt;
  int64_t column = spec.index % grid->columns, row = spec.index / grid->columns;
  auto edge = [](int64_t k, int64_t size, int64_t parts) { return int(k * size / parts); };
  TileBounds r;
  r.x0 = edge(column, width, grid->columns);
  r.y0 = edge(row, height, grid->rows);
  r.width = edge(column + 1, width, grid->columns) - r.x0;
  r.height = edge(row + 1, height, grid->rows) - r.y0;
  return r;
}

std::string formatTilePlacement(const TilePlacement &p) {
  return std::to_string(p.spec.index) + "/" + std::to_string(p.spec.count) + " " +
         std::to_string(p.fullWidth) + "x" + std::to_string(p.fullHeight) + " " +
         std::to_string(p.x0) + " " + std::to_string(p.y0);
}

std::optional<TilePlacement> parseTilePlacement(const std::string &text, std::string &error) {
  TilePlacement p;
  size_t pos = 0;
  int64_t v[6];
  bool ok = readNumber(text, pos, kMaxTileCount, v[0]) && expect(text, pos, '/') &&
            readNumber(text, pos, kMaxTileCount, v[1]) && expect(text, pos, ' ') &&
            readNumber(text, pos, kMaxPictureSide, v[2]) && expect(text, pos, 'x') &&
            readNumber(text, pos, kMaxPictureSide, v[3]) && expect(text, pos, ' ') &&
            readNumber(text, pos, kMaxPictureSide, v[4]) && expect(text, pos, ' ') &&
            readNumber(text, pos, kMaxPictureSide, v[5]) && pos == text.size();
  if (!ok || v[1] < 1 || v[0] >= v[1] || v[2] < 1 || v[3] < 1) {
    error = "malformed tile placement '" + text + "' (expected \"I/N WxH X0 Y0\")";
    return std::nullopt;
  }
  p.spec = TileSpec{int(v[0]), int(v[1])};
  p.fullWidth = int(v[2]);
  p.fullHeight = int(v[3]);
  p.x0 = int(v[4]);
  p.y0 = int(v[5]);
  return p;
}

Image cropImage(const Image &full, const TileBounds &rect) {
  Image tile(rect.width, rect.height);
  for (int y = 0; y < rect.height; ++y)
    for (int x = 0; x < rect.width; ++x) tile.at(x, y) = full.at(rect.x0 + x, rect.y0 + y);
  return tile;
}

} // namespace imagin
