// A 4-wide (or 8-wide) BVH collapsed from the binary SAH tree of CompactBvh (Wald et al.
// 2008, "Getting rid of packets"; the collapse of Pinto 2010 / Embree): each
// node holds the float boxes of up to four children in structure-of-arrays
// form, so one SIMD slab test (WideBvhTraversal.h) tests all four. The 8-wide
// form is traversed with AVX2 where the CPU has it (SphereSetAvx2.cpp). Leaves are
// child slots (first primitive slot and count) in the same leaf order as the
// binary tree: the caller's primitive records keep their order.
//
// The slab test runs in float. It stays conservative (it never rejects a box
// that the double-precision test would accept) because the per-ray constants
// (WideRay) widen every box by a margin larger than all float rounding of the
// test, and rays whose constants do not fit in floats take a double test.
#pragma once

#include "runtime/accel/CompactBvh.h"

#include <cstdint>
#include <vector>

namespace imagin {

// A node of a W-wide tree (W = 4: SSE, 128 bytes, two cache lines; W = 8:
// AVX2, 240 bytes, 16-byte aligned and read with unaligned 8-float loads: not
// padded to 256, which would be a sixteenth more memory per sphere).
template <int W> struct alignas(W == 8 ? 16 : 64) WideNode {
  static constexpr int kWidth = W;
  static constexpr uint32_t kEmpty = 0xffffffffu;
  float box[6][W];          // rows lo.x lo.y lo.z hi.x hi.y hi.z, one column per child
  uint32_t child[W];        // interior child: node index; leaf child: first primitive slot
  uint16_t count[W];        // primitives of a leaf child; 0 for an interior or empty child
  bool isEmpty(int k) const { return child[k] == kEmpty; }
  bool isLeaf(int k) const { return count[k] > 0; }
};
using WideBvhNode = WideNode<4>;
using WideBvhNode8 = WideNode<8>;
static_assert(sizeof(WideNode<4>) == 128, "a 4-wide node is two cache lines");
static_assert(sizeof(WideNode<8>) == 240, "an 8-wide node is 240 bytes");

template <int W> class WideTree {
public:
  using Node = WideNode<W>;
  // Collapses `binary` (whose leaves refer to primitive slots) into W-wide nodes.
  void collapse(const CompactBvh &binary);

  const std::vector<Node> &nodes() const { return nodes_; }
  bool empty() const { return nodes_.empty(); }
  size_t memoryBytes() const { return nodes_.capacity() * sizeof(Node); }
  // The box of everything, and per axis the largest coordinate magnitude of it
  // (what the float slab test's error margin is proportional to).
  const Bounds3 &bounds() const { return bounds_; }
  double extentMagnitude(int axis) const { return magnitude_[axis]; }
  const double *extentMagnitudes() const { return magnitude_; }
  // Levels of wide nodes below the root.
  int depth() const { return depth_; }

private:
  std::vector<Node> nodes_;
  Bounds3 bounds_;
  double magnitude_[3] = {0, 0, 0};
  int depth_ = 0;
};
using WideBvh = WideTree<4>;
using WideBvh8 = WideTree<8>;
extern template class WideTree<4>;
extern template class WideTree<8>;

// The constants of one ray for the float slab test of a WideBvh. For axis a the
// entry distance of a child's slab is (near plane - nearOrigin[a]) * inv[a] and
// the exit distance (far plane - farOrigin[a]) * inv[a]: the two origins are the
// ray origin moved by the safety margin towards and away from the box, rounded
// to floats in the safe direction, so the float test equals the exact test of
// boxes grown by the margin. `floatSafe` is false when a constant does not fit
// in a float (huge coordinates, denormal directions): the caller tests in double.
struct WideRay {
  float inv[3], nearOrigin[3], farOrigin[3];
  int nearRow[3], farRow[3];   // rows of WideBvhNode::box
  bool floatSafe = true;
  // For the double fallback.
  double o[3], invD[3];

  // `magnitude`: the tree's extentMagnitudes().
  WideRay(const Ray &ray, const double magnitude[3]);
  template <int W> WideRay(const Ray &ray, const WideTree<W> &tree) : WideRay(ray, tree.extentMagnitudes()) {}
};

// Rounds towards -inf / +inf (a float never above / below x; NaN stays NaN).
// The neighbour of a float is one step of its bit pattern (away from zero for
// a magnitude increase, towards it for a decrease).
inline float floatStep(float f, bool up) {
  if (f == 0) return up ? 0x1p-149f : -0x1p-149f;
  uint32_t bits;
  __builtin_memcpy(&bits, &f, 4);
  bits += (up == (f > 0)) ? 1 : uint32_t(-1);
  __builtin_memcpy(&f, &bits, 4);
  return f;
}
inline float floatDown(double x) {
  float f = float(x);
  return double(f) > x ? floatStep(f, false) : f;
}
inline float floatUp(double x) {
  float f = float(x);
  return double(f) < x ? floatStep(f, true) : f;
}

} // namespace imagin
