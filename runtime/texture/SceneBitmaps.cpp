// Decoding a scene's bitmaps before rendering (SceneBitmaps.h).
#include "runtime/texture/SceneBitmaps.h"

#include <map>
#include <mutex>
#include <unordered_map>

namespace imagin {

namespace {

class SceneBitmapLoader {
public:
  explicit SceneBitmapLoader(const ErrorSink &sink) : sink_(sink) {}

  void object(Object &o) {
    // Attached to the pattern, which the copies of a layer share (its bitmap
    // field is mutable for that); a layer without one names no file, and the
    // shared default pattern must not be written.
    for (TextureLayer &l : o.textures)
      if (l.kind == TextureLayer::Kind::Bitmap && !l.pattern.empty())
        l.pattern->bitmap = decoded(l.pattern->file, l.loc.locId);
    for (BumpsLayer &l : o.bumps)
      if (l.kind == BumpsLayer::Kind::Bitmap) l.bitmap = decoded(l.file, l.loc.locId);
    for (Object &child : o.children) object(child);
  }
  bool ok() const { return ok_; }

private:
  std::shared_ptr<const BitmapImage> decoded(const std::string &file, uint32_t locId) {
    if (file.empty()) return nullptr;
    auto it = files_.find(file);
    if (it != files_.end()) return it->second;
    auto image = std::make_shared<BitmapImage>();
    std::string why;
    std::shared_ptr<const BitmapImage> result;
    if (decodeBitmapFile(file, *image, why)) {
      result = std::move(image);
    } else {
      ok_ = false;
      if (sink_.error) sink_.error(locId, "cannot use the bitmap '" + file + "': " + why);
    }
    files_.emplace(file, result);
    return result;
  }

  const ErrorSink &sink_;
  std::map<std::string, std::shared_ptr<const BitmapImage>> files_;   // null: failed, reported
  bool ok_ = true;
};

// The process-wide cache for scenes rendered without loadSceneBitmaps.
class SharedBitmapCache {
public:
  const BitmapImage *get(const std::string &file) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = files_.find(file);
    if (it == files_.end()) {
      auto image = std::make_unique<BitmapImage>();
      std::string why;
      if (!decodeBitmapFile(file, *image, why)) image.reset();
      it = files_.emplace(file, std::move(image)).first;
    }
    return it->second.get();
  }

private:
  std::mutex mutex_;
  std::map<std::string, std::unique_ptr<const BitmapImage>> files_;   // never erased: pointers stay valid
};

SharedBitmapCache &sharedCache() {
  static SharedBitmapCache cache;
  return cache;
}

} // namespace

bool loadSceneBitmaps(Scene &scene, const ErrorSink &sink) {
  SceneBitmapLoader loader(sink);
  for (Object &o : scene.objects) loader.object(o);
  return loader.ok();
}

const BitmapImage *layerBitmap(const std::shared_ptr<const BitmapImage> &attached, const std::string &file) {
  if (attached) return attached.get();
  if (file.empty()) return nullptr;
  // Each thread remembers what it looked up, so hits take no lock.
  thread_local std::unordered_map<std::string, const BitmapImage *> seen;
  auto it = seen.find(file);
  if (it != seen.end()) return it->second;
  const BitmapImage *image = sharedCache().get(file);
  seen.emplace(file, image);
  return image;
}

} // namespace imagin
