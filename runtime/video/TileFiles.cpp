// Tile files: a PNG of the tile's pixels with its placement in a tEXt chunk.
#include "runtime/video/PngRows.h"
#include "runtime/video/TemporaryOutput.h"
#include "runtime/video/Tiles.h"

namespace imagin {

namespace {
const char *const kTileKey = "imaginc-tile";
}

bool writeTilePng(const Image &tile, const TilePlacement &placement, int bits,
                  const std::string &path, std::string &error) {
  if (bits != 8 && bits != 16) {
    error = "tile depth must be 8 or 16 bits";
    return false;
  }
  // The placement must be the one the split gives, or merging will refuse it.
  auto rect = tileRect(placement.spec, placement.fullWidth, placement.fullHeight, error);
  if (!rect) return false;
  if (rect->x0 != placement.x0 || rect->y0 != placement.y0 || rect->width != tile.width ||
      rect->height != tile.height) {
    error = "tile " + formatTilePlacement(placement) + " of size " +
            std::to_string(tile.width) + "x" + std::to_string(tile.height) +
            " is not where the split puts it";
    return false;
  }
  TemporaryOutput out(path);
  PngRowWriter writer;
  if (!writer.open(out.path(), tile.width, tile.height, bits,
                   {{kTileKey, formatTilePlacement(placement)}}, error))
    return false;
  std::vector<unsigned char> row(size_t(tile.width) * 3 * size_t(bits / 8));
  for (int y = 0; y < tile.height; ++y) {
    quantizePngRow(tile, y, bits, row.data());   // exactly as writePng quantises
    if (!writer.writeRow(row.data(), error)) return false;
  }
  if (!writer.finish(error)) return false;
  return out.commit(error);
}

bool writeTileOfImage(const Image &full, const TileSpec &spec, int bits,
                      const std::string &path, std::string &error) {
  auto rect = tileRect(spec, full.width, full.height, error);
  if (!rect) return false;
  TilePlacement p{spec, full.width, full.height, rect->x0, rect->y0};
  return writeTilePng(cropImage(full, *rect), p, bits, path, error);
}

bool readTileInfo(const std::string &path, TileFileInfo &info, std::string &error) {
  PngRowReader reader;
  if (!reader.open(path, error)) return false;
  std::string text = reader.text(kTileKey);
  if (text.empty()) {
    error = "'" + path + "' is not a tile (no \"" + std::string(kTileKey) + "\" text chunk)";
    return false;
  }
  auto placement = parseTilePlacement(text, error);
  if (!placement) {
    error = "'" + path + "': " + error;
    return false;
  }
  info.path = path;
  info.placement = *placement;
  info.width = reader.width();
  info.height = reader.height();
  info.bits = reader.bits();
  return true;
}

} // namespace imagin
