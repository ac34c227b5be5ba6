// img_texture_bitmap and img_bumps_bitmap: bitmap sampling for generated
// texture and bumps code (ShaderHelpers.h).
#include "runtime/texture/ShaderHelpers.h"

#include "runtime/texture/BitmapSampling.h"
#include "runtime/texture/SceneBitmaps.h"

#include <memory>
#include <string>
#include <unordered_map>

namespace {

// The same picture the generic path samples: the layer's attached image and
// the process-wide cache both come from decoding this file. Keyed by the
// address of the generated code's constant string, so a hit builds no
// std::string and takes no lock after the first; the name is compared too,
// since a later module (watch mode, another JIT session) may put another
// file's name at the address of a freed one. Null: unusable.
const imagin::BitmapImage *compiledBitmapImage(const char *file) {
  using namespace imagin;
  struct Seen {
    std::string name;
    const BitmapImage *image;
  };
  thread_local std::unordered_map<const char *, Seen> seen;
  auto it = seen.find(file);
  if (it == seen.end() || it->second.name != file) {
    static const std::shared_ptr<const BitmapImage> none;
    Seen entry{std::string(file), layerBitmap(none, std::string(file))};
    it = seen.insert_or_assign(file, std::move(entry)).first;
  }
  return it->second.image;
}

// The picture of `file` and the stencil of the point (x, y) on it; null
// where there is no usable picture or the point lies outside it.
const imagin::BitmapImage *stencilAt(const char *file, double x, double y, double resolution, int32_t mosaic,
                                     int32_t interpolation, imagin::BitmapStencil &s) {
  using namespace imagin;
  if (!file) return nullptr;
  const BitmapImage *image = compiledBitmapImage(file);
  if (!image) return nullptr;
  s = bitmapStencil(*image, x, y, resolution, mosaic != 0, static_cast<Interpolation>(interpolation));
  return s.inside ? image : nullptr;
}

} // namespace

extern "C" double img_texture_bitmap(const char *file, double x, double y, double resolution, int32_t mosaic,
                                     int32_t interpolation, double rgb[3]) {
  using namespace imagin;
  rgb[0] = rgb[1] = rgb[2] = 0;
  BitmapStencil s;
  const BitmapImage *image = stencilAt(file, x, y, resolution, mosaic, interpolation, s);
  if (!image) return 0;
  double coverage = 0;
  Color c = bitmapColor(*image, s, &coverage);
  rgb[0] = c.x;
  rgb[1] = c.y;
  rgb[2] = c.z;
  return coverage;
}

extern "C" int32_t img_bumps_bitmap(const char *file, double x, double y, double resolution, int32_t mosaic,
                                    int32_t interpolation, double out[3]) {
  using namespace imagin;
  out[0] = out[1] = out[2] = 0;
  BitmapStencil s;
  const BitmapImage *image = stencilAt(file, x, y, resolution, mosaic, interpolation, s);
  if (!image) return 0;
  double gradient[2];
  out[0] = bitmapGrayLevel(*image, s, gradient);
  out[1] = gradient[0];
  out[2] = gradient[1];
  return 1;
}
