// Boolean operations on sorted lists of disjoint parameter intervals: the
// heart of CSG. Each result boundary is the crossing of the operand that caused
// it, so normals and surface properties come from the right child; a boundary
// contributed by the subtracted operand of a difference has its normal flipped.
//
// Coincident boundaries (t equal) are ordered so that entering the operand as
// used (B itself, or the complement of B in a difference) comes first: two
// solids touching along a face merge without an inner surface, and a
// subtraction flush with a face leaves no zero-thickness sliver. Empty result
// intervals are dropped.
//
// Clipped lists. A query that only needs the boundaries with lo <= t <= hi
// (the nearest crossing in (tMin, tMax), a shadow segment) may drop every
// interval that ends before lo or begins after hi: the membership of the line
// at every t >= lo up to hi, and just before lo, is unchanged, so the sweep
// gives exactly the same result boundaries there (the same crossings, in the
// same order). Only boundaries outside [lo, hi] may differ. SpanStack is the
// scratch those lists are built in, without a fresh list per node and ray.
#pragma once

#include "runtime/render/SceneHit.h"

#include <cstddef>
#include <memory>

namespace imagin {

enum class SpanOp { Union, Intersection, Difference };

void combineSpans(const SpanList &a, const SpanList &b, SpanOp op, SpanList &out);

// Whether t lies strictly inside one of the intervals.
bool insideSpans(const SpanList &spans, double t);

// Whether an interval can hold a boundary in [lo, hi]: it does not end before
// lo nor begin after hi (a NaN end keeps it, as the unclipped list would).
inline bool spanTouches(const Span &s, double lo, double hi) { return !(s.leave.t < lo) && !(s.enter.t > hi); }

// A stack of spans: each CSG node appends its operands' lists on top, combines
// them and leaves only its result. Grows by doubling and never shrinks, so a
// thread that keeps one allocates only while its deepest tree is first met.
class SpanStack {
public:
  size_t size() const { return size_; }
  Span *data() { return data_.get(); }
  const Span *data() const { return data_.get(); }
  Span &operator[](size_t i) { return data_[i]; }
  const Span &operator[](size_t i) const { return data_[i]; }
  void push(const Span &s) {
    if (size_ == capacity_) {
      Span copy = s;   // s may live in the storage that grows
      reserve(1);
      data_[size_++] = copy;
      return;
    }
    data_[size_++] = s;
  }
  void truncate(size_t n) { size_ = n < size_ ? n : size_; }
  // Room for n more spans, so that pointers into the stack stay valid while
  // at most n are pushed.
  void reserve(size_t more);

private:
  std::unique_ptr<Span[]> data_;
  size_t size_ = 0, capacity_ = 0;
};

// The sweep of combineSpans over a = stack[aBegin, bBegin) and
// b = stack[bBegin, size): leaves only the result, from aBegin on, keeping
// the result intervals that touch [lo, hi] (all of them for the whole line).
void combineOnStack(SpanStack &stack, size_t aBegin, size_t bBegin, SpanOp op, double lo, double hi);

} // namespace imagin
