// Runs a function over the tiles of a picture on a pool of threads. Workers
// take the next tile from an atomic counter, so fast threads take more tiles
// (the balancing of work stealing without its queues); each tile is computed
// by exactly one thread, and its pixels depend on nothing but their position,
// so the picture is the same for every thread count.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>

namespace imagin {

struct TileRect {
  int x0, y0, x1, y1;   // [x0, x1) × [y0, y1)
};

// `tile` is called with the tile and the index of the worker (0 … threads-1).
// `tick` is called on the calling thread about every 200 ms with the fraction
// done, until every tile is finished. threads <= 0: every core.
void runTiles(int width, int height, int tileSize, int threads,
              const std::function<void(const TileRect &, int worker)> &tile,
              const std::function<void(double fraction)> &tick);

int resolveThreadCount(int requested);

// Which rows of a runTiles picture are finished: told of each tile as it is
// done, it calls rowsFinal(y0, y1) once for each band of tiles (the tiles of
// one row of tiles) when its last tile is done, on that tile's thread.
class TileBands {
public:
  TileBands(int width, int height, int tileSize, std::function<void(int y0, int y1)> rowsFinal);
  ~TileBands();
  void tileDone(const TileRect &tile);

private:
  int height_, tileSize_, tilesX_;
  std::function<void(int, int)> rowsFinal_;
  struct Counts;
  std::unique_ptr<Counts> left_;   // by band: tiles not done yet
};

// The render workers' ray counters live in one vector of uint64_t, each in a
// 64-byte line of its own, with a spare line before the first and after the
// last: a counter is written on every ray, and its line must not hold anything
// another thread reads (the vector's block need not start on a line, and the
// heap's neighbours of a small block are the scene's objects, which every ray
// reads). Size the vector with rayCounterSize, index it with rayCounterSlot.
inline size_t rayCounterSlot(int worker) { return size_t(worker + 1) * 8; }
inline size_t rayCounterSize(int threads) { return size_t(threads + 2) * 8; }

} // namespace imagin
