// Atomic-counter tile pool.
#include "runtime/render/TileScheduler.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace imagin {

int resolveThreadCount(int requested) {
  if (requested > 0) return std::min(requested, 256);
  unsigned hw = std::thread::hardware_concurrency();
  return hw > 0 ? int(std::min(hw, 256u)) : 1;
}

struct TileBands::Counts {
  std::vector<std::atomic<int>> left;
  explicit Counts(size_t n) : left(n) {}
};

TileBands::TileBands(int width, int height, int tileSize, std::function<void(int, int)> rowsFinal)
    : height_(height), tileSize_(std::max(1, tileSize)), tilesX_((width + tileSize_ - 1) / tileSize_),
      rowsFinal_(std::move(rowsFinal)) {
  const int bands = height > 0 ? (height + tileSize_ - 1) / tileSize_ : 0;
  left_ = std::make_unique<Counts>(size_t(std::max(bands, 0)));
  for (auto &n : left_->left) n.store(tilesX_, std::memory_order_relaxed);
}

TileBands::~TileBands() = default;

void TileBands::tileDone(const TileRect &tile) {
  if (!rowsFinal_) return;
  const size_t band = size_t(tile.y0 / tileSize_);
  if (band >= left_->left.size()) return;
  // acq_rel: the thread that finishes a band sees the pixels of its other tiles.
  if (left_->left[band].fetch_sub(1, std::memory_order_acq_rel) == 1)
    rowsFinal_(int(band) * tileSize_, std::min(height_, int(band + 1) * tileSize_));
}

void runTiles(int width, int height, int tileSize, int threads,
              const std::function<void(const TileRect &, int)> &tile,
              const std::function<void(double)> &tick) {
  tileSize = std::max(1, tileSize);
  const int tilesX = (width + tileSize - 1) / tileSize, tilesY = (height + tileSize - 1) / tileSize;
  const int total = tilesX * tilesY;
  if (total <= 0) return;
  threads = std::min(resolveThreadCount(threads), total);
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::mutex mutex;
  std::condition_variable finished;

  auto work = [&](int worker) {
    for (;;) {
      int i = next.fetch_add(1, std::memory_order_relaxed);
      if (i >= total) break;
      int tx = i % tilesX, ty = i / tilesX;
      TileRect r{tx * tileSize, ty * tileSize, std::min(width, (tx + 1) * tileSize),
                 std::min(height, (ty + 1) * tileSize)};
      tile(r, worker);
      if (done.fetch_add(1) + 1 == total) {
        std::lock_guard<std::mutex> lock(mutex);
        finished.notify_all();
      }
    }
  };

  std::vector<std::thread> pool;
  for (int w = 1; w < threads; ++w) pool.emplace_back(work, w);
  if (!tick) {
    work(0);
  } else {
    // The calling thread reports progress while the pool works; with a single
    // thread it works too, between reports.
    if (threads == 1) pool.emplace_back(work, 0);
    std::unique_lock<std::mutex> lock(mutex);
    while (done.load() < total) {
      finished.wait_for(lock, std::chrono::milliseconds(200));
      tick(double(done.load()) / total);
    }
  }
  for (std::thread &t : pool) t.join();
}

} // namespace imagin
