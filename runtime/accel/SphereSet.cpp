// The sphere set's build (records reordered into the tree's leaf order, the
// binary tree collapsed into the wide one) and queries.
#include "runtime/accel/SphereSet.h"

#include "runtime/accel/SphereSetAvx2.h"
#include "runtime/accel/WideBvhTraversal.h"

#include <cstdlib>

namespace imagin {

namespace {
// The binary tree's SAH parameters. A node costs three sphere tests and leaves
// hold up to eight: leaves of about three spheres, and a wide tree of about 24
// bytes per sphere instead of 40 at cost 2 (the 200-byte budget per sphere),
// at the same measured ray rate (the division-free rejection makes the extra
// sphere tests cheap).
constexpr int kMaxLeafSpheres = 8;
constexpr float kNodeCost = 3.0f;
} // namespace

bool SphereSet::avx2Available() { return avx2::available(); }

void SphereSet::build(Traversal traversal) {
  const uint32_t n = uint32_t(records_.size());
  CompactBvh binary;
  binary.build(n, [&](uint32_t i) {
    const Record &s = records_[i];
    Vec3 c{s.cx, s.cy, s.cz}, r{s.r, s.r, s.r};
    return Bounds3{c - r, c + r};
  }, kMaxLeafSpheres, kNodeCost);
  // Records in leaf order: a leaf's spheres are adjacent in memory. Permuted
  // in place, cycle by cycle (slot i takes the record at order[i]): no second
  // copy of the records, whose fresh pages cost more than the moves at 10^6.
  const std::vector<uint32_t> &order = binary.order();
  {
    std::vector<bool> placed(n, false);
    for (uint32_t i = 0; i < n; ++i) {
      if (placed[i]) continue;
      const Record record = records_[i];
      const uint32_t payload = payload_[i];
      uint32_t j = i;
      for (;;) {
        placed[j] = true;
        const uint32_t k = order[j];
        if (k == i) break;
        records_[j] = records_[k];
        payload_[j] = payload_[k];
        j = k;
      }
      records_[j] = record;
      payload_[j] = payload;
    }
  }
  records_.shrink_to_fit();
  payload_.shrink_to_fit();
  binary.releaseOrder();
  const bool wide8 =
      traversal == Traversal::Avx2 || (traversal == Traversal::Auto && !std::getenv("IMAGIN_NO_AVX2"));
  if (wide8 && avx2::available()) {
    bvh_ = WideBvh();
    bvh8_.collapse(binary);
  } else {
    bvh8_ = WideBvh8();
    bvh_.collapse(binary);
  }
}

namespace {

// Runs walk(test) with the float test, or the double one for rays whose
// constants do not fit in floats.
template <class Walk> void withBoxTest(const WideRay &r, Walk &&walk) {
  if (r.floatSafe) walk(wide::FloatBoxTest(r));
  else walk(wide::DoubleBoxTest(r));
}

} // namespace

template <bool kCount>
bool SphereSet::nearestWith(const Ray &ray, double tMin, double tMax, uint32_t &slot, double &t,
                            TraversalCounts *counts) const {
  const double a = dot(ray.dir, ray.dir);
  if (!(a > 0)) return false;
  if (records_.size() <= kDirectTestMax) {
    if constexpr (kCount) counts->spheres += records_.size();
    bool found = false;
    for (size_t i = 0; i < records_.size(); ++i) {
      double th;
      if (crossing(records_[i], ray, a, tMin, tMax, th)) {
        tMax = t = th;
        slot = uint32_t(i);
        found = true;
      }
    }
    return found;
  }
  if (usesAvx2()) {
    if constexpr (kCount) return avx2::sphereNearestCounted(bvh8_, records_.data(), ray, a, tMin, tMax, slot, t, *counts);
    else return avx2::sphereNearest(bvh8_, records_.data(), ray, a, tMin, tMax, slot, t);
  }
  if (bvh_.empty()) return false;
  bool found = false;
  const Record *records = records_.data();
  const WideRay r(ray, bvh_);
  auto visit = [counts] {
    if constexpr (kCount) ++counts->nodes;
  };
  withBoxTest(r, [&](const auto &test) {
    wide::nearest(bvh_, test, tMin, tMax, [&](uint32_t first, uint32_t count, double &tFar) {
      if constexpr (kCount) {
        ++counts->leaves;
        counts->spheres += count;
      }
      for (uint32_t i = first; i < first + count; ++i) {
        double th;
        if (crossing(records[i], ray, a, tMin, tFar, th)) {
          tFar = th;
          slot = i;
          found = true;
        }
      }
      return false;
    }, visit);
  });
  if (found) t = tMax;
  return found;
}

bool SphereSet::nearest(const Ray &ray, double tMin, double tMax, uint32_t &payload, double &t) const {
  uint32_t slot;
  if (!nearestWith<false>(ray, tMin, tMax, slot, t, nullptr)) return false;
  payload = payload_[slot];
  return true;
}

bool SphereSet::nearestCounted(const Ray &ray, double tMin, double tMax, uint32_t &payload, double &t,
                               TraversalCounts &counts) const {
  uint32_t slot;
  if (!nearestWith<true>(ray, tMin, tMax, slot, t, &counts)) return false;
  payload = payload_[slot];
  return true;
}

bool SphereSet::any(const Ray &ray, double tMin, double tMax) const {
  const double a = dot(ray.dir, ray.dir);
  if (!(a > 0)) return false;
  if (records_.size() <= kDirectTestMax) {
    for (const Record &s : records_) {
      double th;
      if (crossing(s, ray, a, tMin, tMax, th)) return true;
    }
    return false;
  }
  if (usesAvx2()) return avx2::sphereAny(bvh8_, records_.data(), ray, a, tMin, tMax);
  if (bvh_.empty()) return false;
  bool found = false;
  const Record *records = records_.data();
  const WideRay r(ray, bvh_);
  withBoxTest(r, [&](const auto &test) {
    wide::any(bvh_, test, tMin, tMax, [&](uint32_t first, uint32_t count) {
      for (uint32_t i = first; i < first + count; ++i) {
        double th;
        if (crossing(records[i], ray, a, tMin, tMax, th)) return found = true;
      }
      return false;
    });
  });
  return found;
}

void SphereSet::candidateSlots(const Ray &ray, double tMin, double tMax, std::vector<uint32_t> &out) const {
  out.clear();
  auto collect = [&](uint32_t first, uint32_t count) {
    for (uint32_t i = first; i < first + count; ++i) out.push_back(i);
    return false;
  };
  if (usesAvx2()) {
    // Not on the hot path (CSG queries of the set): the double test suffices.
    const WideRay r(ray, bvh8_);
    wide::any(bvh8_, wide::DoubleBoxTest(r), tMin, tMax, collect);
    return;
  }
  if (bvh_.empty()) return;
  const WideRay r(ray, bvh_);
  withBoxTest(r, [&](const auto &test) { wide::any(bvh_, test, tMin, tMax, collect); });
}

} // namespace imagin
