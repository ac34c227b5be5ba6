// Text: clusters of glyph prisms (see TextShape.h).
#include "runtime/shapes/TextShape.h"

#include "runtime/shapes/GlyphOutline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace imagin {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Vec3 inverse(Vec3 d) { return {1 / d.x, 1 / d.y, 1 / d.z}; }

// Union-find over glyph boxes: glyphs whose boxes overlap (or touch) end up
// in one cluster, so one winding rule covers every overlap.
std::vector<int> clusterOf(const std::vector<const GlyphLayout::Glyph *> &glyphs) {
  std::vector<int> parent(glyphs.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (size_t i = 0; i < glyphs.size(); ++i)
    for (size_t j = i + 1; j < glyphs.size(); ++j) {
      const auto &a = *glyphs[i], &b = *glyphs[j];
      if (a.minX <= b.maxX && b.minX <= a.maxX && a.minY <= b.maxY && b.minY <= a.maxY)
        parent[find(int(i))] = find(int(j));
    }
  for (size_t i = 0; i < glyphs.size(); ++i) parent[i] = find(int(i));
  return parent;
}

} // namespace

TextShape::TextShape(Vec3 first, Vec3 second, const std::vector<std::vector<Curve2D>> &clusters,
                     double conicFactor, bool closed, bool sturm)
    : closed_(closed) {
  uint32_t faceBase = 0;
  for (const auto &curves : clusters) {
    Part part;
    part.prism = std::make_unique<PrismShape>(first, second, curves, conicFactor, closed, sturm);
    part.box = part.prism->bounds();
    part.faceBase = faceBase;
    part.faceCount = uint32_t(PrismShape::kFirstWall + curves.size());
    faceBase += part.faceCount;
    bounds_.extend(part.box);
    parts_.push_back(std::move(part));
  }
}

bool TextShape::intersect(const Ray &ray, double tMin, double tMax, Hit &hit) const {
  const Vec3 inv = inverse(ray.dir);
  bool found = false;
  double best = tMax;
  for (const Part &part : parts_) {
    double t0, t1;
    if (!rayBoxInterval(part.box, ray, inv, tMin, best, t0, t1)) continue;
    Hit h;
    if (part.prism->intersect(ray, tMin, best, h)) {
      hit = toText(part, h);
      best = h.t;
      found = true;
    }
  }
  return found;
}

void TextShape::intervals(const Ray &ray, IntervalList &out) const {
  if (!closed_) return;
  const Vec3 inv = inverse(ray.dir);
  const size_t first = out.size();
  for (const Part &part : parts_) {
    double t0, t1;
    if (!rayBoxInterval(part.box, ray, inv, -kInf, kInf, t0, t1)) continue;
    IntervalList spans;
    part.prism->intervals(ray, spans);
    for (const Interval &s : spans) out.push_back({toText(part, s.enter), toText(part, s.leave)});
  }
  // The clusters are disjoint solids: their intervals never overlap, sorting
  // them is the whole union.
  std::sort(out.begin() + first, out.end(),
            [](const Interval &a, const Interval &b) { return a.enter.t < b.enter.t; });
}

void TextShape::crossings(const Ray &ray, HitList &out) const {
  const Vec3 inv = inverse(ray.dir);
  const size_t first = out.size();
  for (const Part &part : parts_) {
    double t0, t1;
    if (!rayBoxInterval(part.box, ray, inv, -kInf, kInf, t0, t1)) continue;
    HitList hits;
    part.prism->crossings(ray, hits);
    for (const Hit &h : hits) out.push_back(toText(part, h));
  }
  std::sort(out.begin() + first, out.end(), [](const Hit &a, const Hit &b) { return a.t < b.t; });
}

bool TextShape::inside(Vec3 p) const {
  for (const Part &part : parts_)
    if (part.box.contains(p) && part.prism->inside(p)) return true;
  return false;
}

const TextShape::Part &TextShape::partOf(const Hit &hit, Hit &local) const {
  auto it = std::upper_bound(parts_.begin(), parts_.end(), hit.face,
                             [](uint32_t f, const Part &part) { return f < part.faceBase; });
  const Part &part = it == parts_.begin() ? parts_.front() : *(it - 1);
  local = hit;
  local.face = hit.face - part.faceBase;
  return part;
}

SurfacePoint TextShape::surface(Vec3 p, const Hit &hit) const {
  Hit local;
  return partOf(hit, local).prism->surface(p, local);
}

bool TextShape::tangents(Vec3 p, const Hit &hit, Vec3 &dPdu, Vec3 &dPdv) const {
  Hit local;
  return partOf(hit, local).prism->tangents(p, local, dPdu, dPdv);
}

bool textClusters(const Object &o, std::vector<std::vector<Curve2D>> &clusters, std::string &why) {
  clusters.clear();
  const double dimension = o.scalars.empty() ? 1 : o.scalars[0];
  GlyphLayout layout;
  if (!layoutGlyphs(o.sweep->font, o.sweep->text, o.sweep->spacing, layout, why)) return false;
  if (!layout.hasInk) return true;

  // The alignment point in em (EnumSet HAlign: none left right center;
  // VAlign: none top bottom center), moved onto the axis.
  double ax = 0, ay = 0;
  switch (o.sweep->hAlignment) {
  case 1: ax = layout.minX; break;
  case 2: ax = layout.maxX; break;
  case 3: ax = 0.5 * (layout.minX + layout.maxX); break;
  default: break;
  }
  switch (o.sweep->vAlignment) {
  case 1: ay = layout.maxY; break;
  case 2: ay = layout.minY; break;
  case 3: ay = 0.5 * (layout.minY + layout.maxY); break;
  default: break;
  }

  std::vector<const GlyphLayout::Glyph *> inked;
  for (const auto &g : layout.glyphs)
    if (!g.curves.empty()) inked.push_back(&g);
  std::vector<int> cluster = clusterOf(inked);
  std::vector<int> slot(inked.size(), -1);
  for (size_t i = 0; i < inked.size(); ++i) {
    int root = cluster[i];
    if (slot[root] < 0) {
      slot[root] = int(clusters.size());
      clusters.emplace_back();
    }
    for (Curve2D c : inked[i]->curves) {
      // Every point by the same expression: paths stay exactly closed. Glyph y
      // goes to -y of the prism frame, so that the text reads correctly seen
      // from the first point's side, looking towards the second: the
      // reference's texts from [0,0,0.1] to [0,0,0] lie on the floor readable
      // from above, and its text from [0,0,0] to [0,0.2,0] stands upright
      // (glyph up = +z) facing a camera on the -y side. (Winding is
      // orientation-free, so the mirror changes no inside/outside.)
      for (int k = 0; k < 4; ++k) {
        c.x[k] = (c.x[k] - ax) * dimension;
        c.y[k] = (ay - c.y[k]) * dimension;
      }
      c.loc = o.loc;
      clusters[slot[root]].push_back(c);
    }
  }
  return true;
}

std::unique_ptr<Shape> makeTextShape(const Object &o, std::string &why) {
  if (o.points.size() < 2) {
    why = "text: missing first or second point";
    return nullptr;
  }
  const double dimension = o.scalars.empty() ? 1 : o.scalars[0];
  if (!isFinite(o.points[0]) || !isFinite(o.points[1]) || !std::isfinite(dimension) ||
      !std::isfinite(o.sweep->spacing) || !std::isfinite(o.sweep->conicFactor)) {
    why = "text: a value is not finite";
    return nullptr;
  }
  if (!(length(o.points[1] - o.points[0]) > 0)) {
    why = "text: the first and second points are the same";
    return nullptr;
  }
  if (!(dimension > 0)) {
    why = "text: the dimension must be positive";
    return nullptr;
  }
  if (!(o.sweep->conicFactor >= 0 && o.sweep->conicFactor <= 1)) {
    why = "text: conic_factor must be between 0 and 1";
    return nullptr;
  }
  std::vector<std::vector<Curve2D>> clusters;
  if (!textClusters(o, clusters, why)) return nullptr;
  if (clusters.empty()) {
    why = "text: the string has no visible character";
    return nullptr;
  }
  for (const auto &c : clusters) {
    size_t bad = 0;
    std::string error = checkPrismPaths(c, bad);
    if (!error.empty()) {
      why = "text: a glyph outline of the font is malformed (" + error + ")";
      return nullptr;
    }
  }
  return std::make_unique<TextShape>(o.points[0], o.points[1], clusters, o.sweep->conicFactor,
                                     o.closure == Closure::Closed, o.sturm);
}

} // namespace imagin
