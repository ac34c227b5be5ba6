// Sweep over the boundaries of both operands in parameter order.
#include "runtime/render/SpanAlgebra.h"

#include <cstring>

namespace imagin {

namespace {

// The k-th boundary of a list: interval k/2, entering when k is even.
struct Cursor {
  const Span *list;
  size_t count;
  size_t k = 0;
  bool done() const { return k >= 2 * count; }
  const SceneHit &hit() const { return (k & 1) ? list[k / 2].leave : list[k / 2].enter; }
  bool entering() const { return (k & 1) == 0; }
};

bool evaluate(SpanOp op, bool inA, bool inB) {
  switch (op) {
  case SpanOp::Union: return inA || inB;
  case SpanOp::Intersection: return inA && inB;
  case SpanOp::Difference: return inA && !inB;
  }
  return false;
}

// Both lists non-empty. emit(span) receives the result intervals in order.
template <class Emit> void sweep(const Span *a, size_t na, const Span *b, size_t nb, SpanOp op, Emit emit) {
  const bool complementB = op == SpanOp::Difference;
  Cursor ca{a, na}, cb{b, nb};
  bool inA = false, inB = false, inside = false;
  SceneHit open;
  while (!ca.done() || !cb.done()) {
    // Pick the next boundary; at equal t, entering (the operand as used) first.
    bool takeA;
    if (ca.done()) takeA = false;
    else if (cb.done()) takeA = true;
    else {
      double ta = ca.hit().t, tb = cb.hit().t;
      if (ta != tb) takeA = ta < tb;
      else {
        bool enterA = ca.entering();
        bool enterB = cb.entering() != complementB;
        takeA = enterA || !enterB;
      }
    }
    SceneHit h;
    if (takeA) {
      h = ca.hit();
      inA = ca.entering();
      ++ca.k;
    } else {
      h = cb.hit();
      inB = cb.entering();
      if (complementB) h.flip = !h.flip;
      ++cb.k;
    }
    bool now = evaluate(op, inA, inB);
    if (now && !inside) {
      open = h;
    } else if (!now && inside) {
      if (h.t > open.t) emit(Span{open, h});
    }
    inside = now;
  }
}

} // namespace

void combineSpans(const SpanList &a, const SpanList &b, SpanOp op, SpanList &out) {
  out.clear();
  if (op == SpanOp::Union) {
    if (a.empty()) { out = b; return; }
    if (b.empty()) { out = a; return; }
  } else if (a.empty() || (op == SpanOp::Intersection && b.empty())) {
    return;
  } else if (b.empty()) {   // difference with nothing
    out = a;
    return;
  }
  sweep(a.data(), a.size(), b.data(), b.size(), op, [&](const Span &s) { out.push_back(s); });
}

bool insideSpans(const SpanList &spans, double t) {
  for (const Span &s : spans)
    if (t > s.enter.t && t < s.leave.t) return true;
  return false;
}

void SpanStack::reserve(size_t more) {
  size_t need = size_ + more;
  if (need <= capacity_) return;
  size_t grown = capacity_ ? capacity_ : 16;
  while (grown < need) grown *= 2;
  std::unique_ptr<Span[]> bigger(new Span[grown]);
  if (size_) std::memcpy(static_cast<void *>(bigger.get()), data_.get(), size_ * sizeof(Span));
  data_ = std::move(bigger);
  capacity_ = grown;
}

void combineOnStack(SpanStack &stack, size_t aBegin, size_t bBegin, SpanOp op, double lo, double hi) {
  const size_t end = stack.size();
  const size_t na = bBegin - aBegin, nb = end - bBegin;
  // The cases where one list is empty pass the other through, as combineSpans does.
  if (nb == 0) {
    if (op == SpanOp::Intersection) stack.truncate(aBegin);
    return;
  }
  if (na == 0) {
    if (op == SpanOp::Union) {
      std::memmove(static_cast<void *>(stack.data() + aBegin), stack.data() + bBegin, nb * sizeof(Span));
      stack.truncate(aBegin + nb);
    } else {
      stack.truncate(aBegin);
    }
    return;
  }
  // Every result interval ends at a distinct boundary that closes it (a
  // leave of A, or a boundary of B): at most na + nb of them.
  const size_t room = na + nb;
  stack.reserve(room);
  Span *base = stack.data();
  Span *out = base + end;
  size_t count = 0;
  sweep(base + aBegin, na, base + bBegin, nb, op, [&](const Span &s) {
    if (count < room && spanTouches(s, lo, hi)) out[count++] = s;
  });
  std::memmove(static_cast<void *>(base + aBegin), out, count * sizeof(Span));
  stack.truncate(aBegin + count);
}

} // namespace imagin
