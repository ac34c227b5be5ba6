// `--tile I/N`: one machine renders one tile of a picture; `merge-tiles`
// assembles the tiles again.
//
// Splitting. N tiles form a grid of C columns by R rows, C * R = N, chosen
// among the divisors of N so that a tile is as close to square as possible
// (smallest |log(tile width / tile height)|; ties: fewer columns). A prime N
// therefore gives N horizontal bands or N vertical strips, whichever is
// squarer (7 tiles of 640x480: 7 strips of 91-92x480). Tiles are numbered from 0 in row-major
// order (left to right, top to bottom), like SLURM_ARRAY_TASK_ID and
// JOB_COMPLETION_INDEX. Column j spans x in [floor(j*W/C), floor((j+1)*W/C)),
// row i spans y in [floor(i*H/R), floor((i+1)*H/R)): integer bounds that
// cover the picture exactly once, sizes differing by at most one pixel.
//
// Tile files. A tile is a PNG (RGB, 8 or 16 bits a channel) of the tile's
// own size whose tEXt chunk "imaginc-tile" records its placement:
//   "I/N WxH X0 Y0"     e.g. "3/4 640x480 320 240"
// (tile I of N of a W x H picture, its top-left corner at X0, Y0).
//
// Merging checks that the tiles are all there once, agree on N, W x H and
// depth, and that each sits exactly where the split puts it (hence they do not
// overlap and cover the picture); it then streams them row by row into the
// full picture, written atomically (memory: a few rows, not the picture).
#pragma once

#include "runtime/image/Image.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace imagin {

// Limits that bound all work on bad input.
constexpr int kMaxTileCount = 65536;
constexpr int kMaxPictureSide = 1 << 20;

struct TileSpec {
  int index = 0, count = 1;   // 0 <= index < count
};

struct TileBounds {
  int x0 = 0, y0 = 0, width = 0, height = 0;
  bool operator==(const TileBounds &) const = default;
};

struct TileGrid {
  int columns = 1, rows = 1;
};

// "I/N" with 0 <= I < N <= kMaxTileCount.
std::optional<TileSpec> parseTileSpec(const std::string &text, std::string &error);

// The grid for `count` tiles of a width x height picture; nullopt (with a
// message) when no grid gives every tile at least one pixel.
std::optional<TileGrid> chooseTileGrid(int count, int width, int height, std::string &error);

// Pixel bounds of tile `spec.index` (uses chooseTileGrid).
std::optional<TileBounds> tileRect(const TileSpec &spec, int width, int height,
                                 std::string &error);

// What a tile file records.
struct TilePlacement {
  TileSpec spec;
  int fullWidth = 0, fullHeight = 0;
  int x0 = 0, y0 = 0;
};

std::string formatTilePlacement(const TilePlacement &p);
std::optional<TilePlacement> parseTilePlacement(const std::string &text, std::string &error);

// The pixels of `rect` of a full-size picture.
Image cropImage(const Image &full, const TileBounds &rect);

// Writes `tile` (already of the tile's size) as a PNG tile file, atomically.
// Samples are quantised exactly as writePng does, so a merged picture equals
// the single render pixel for pixel. `bits` is 8 or 16.
bool writeTilePng(const Image &tile, const TilePlacement &placement, int bits,
                  const std::string &path, std::string &error);

// Renders-then-crops convenience: writes tile `spec` of a full-size picture.
bool writeTileOfImage(const Image &full, const TileSpec &spec, int bits,
                      const std::string &path, std::string &error);

// A tile file's header (read without its pixels).
struct TileFileInfo {
  std::string path;
  TilePlacement placement;
  int width = 0, height = 0, bits = 8;
};
bool readTileInfo(const std::string &path, TileFileInfo &info, std::string &error);

// Checks the tiles (see above) and writes the full picture as a PNG of their
// depth to `output`, atomically. On failure nothing is written under `output`.
bool mergeTiles(const std::vector<std::string> &tilePaths, const std::string &output,
                std::string &error);

} // namespace imagin
