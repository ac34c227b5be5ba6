// A vector for scene records: up to N elements live inside the record, more
// on the heap, with 8 bytes of bookkeeping.
//
// Why: an object's points, scalars and texture layers were std::vectors, 24
// bytes of header each plus a heap block (32 bytes at least, with malloc's
// header) for a sphere's one centre, one radius and one layer: 152 of the 648
// bytes a sphere of a loop cost, the layer itself aside. Here a sphere's
// centre, radius and solid layer sit in its record.
//
// Unlike SmallVector (runtime/shapes), which is per-ray scratch of plain
// data, this one is packed (the inline elements share their bytes with the
// heap pointer), holds any type that moves without throwing, and compares by
// value. Readers that take any contiguous run of elements take a std::span.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <new>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace imagin {

template <class T, uint32_t N> class InlineVector {
  static_assert(N >= 1, "at least one element inline");
  static_assert(std::is_nothrow_move_constructible_v<T>, "elements move without throwing");
  static_assert(alignof(T) <= alignof(std::max_align_t), "the heap blocks come from operator new");

public:
  using value_type = T;
  using iterator = T *;
  using const_iterator = const T *;

  InlineVector() = default;
  InlineVector(std::initializer_list<T> values) { assign(values.begin(), values.end()); }
  InlineVector(const InlineVector &o) { assign(o.begin(), o.end()); }
  InlineVector(InlineVector &&o) noexcept { take(o); }
  ~InlineVector() { release(); }

  InlineVector &operator=(const InlineVector &o) {
    if (this != &o) assign(o.begin(), o.end());
    return *this;
  }
  InlineVector &operator=(InlineVector &&o) noexcept {
    if (this != &o) {
      release();
      take(o);
    }
    return *this;
  }
  InlineVector &operator=(std::initializer_list<T> values) {
    assign(values.begin(), values.end());
    return *this;
  }

  // The elements become copies of [first, last), which may lie in this vector.
  void assign(const T *first, const T *last) {
    InlineVector fresh;
    fresh.reserve(size_t(last - first));
    for (const T *p = first; p != last; ++p) fresh.emplace_back(*p);
    *this = std::move(fresh);
  }

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  size_t capacity() const { return capacity_; }
  T *data() { return onHeap() ? s_.heap : reinterpret_cast<T *>(s_.inline_); }
  const T *data() const { return onHeap() ? s_.heap : reinterpret_cast<const T *>(s_.inline_); }
  T &operator[](size_t i) { return data()[i]; }
  const T &operator[](size_t i) const { return data()[i]; }
  const T &at(size_t i) const {
    if (i >= size_) throw std::out_of_range("InlineVector::at");
    return data()[i];
  }
  T &at(size_t i) {
    if (i >= size_) throw std::out_of_range("InlineVector::at");
    return data()[i];
  }
  T *begin() { return data(); }
  T *end() { return data() + size_; }
  const T *begin() const { return data(); }
  const T *end() const { return data() + size_; }
  T &front() { return data()[0]; }
  const T &front() const { return data()[0]; }
  T &back() { return data()[size_ - 1]; }
  const T &back() const { return data()[size_ - 1]; }

  void clear() {
    std::destroy(begin(), end());
    size_ = 0;
  }
  template <class... A> T &emplace_back(A &&...args) {
    if (size_ == capacity_) {
      T made(std::forward<A>(args)...);   // the arguments may refer to an element
      grow(size_t(capacity_) * 2);
      return *::new (static_cast<void *>(data() + size_++)) T(std::move(made));
    }
    return *::new (static_cast<void *>(data() + size_++)) T(std::forward<A>(args)...);
  }
  void push_back(const T &v) { emplace_back(v); }
  void push_back(T &&v) { emplace_back(std::move(v)); }
  void reserve(size_t n) {
    if (n > capacity_) grow(n);
  }
  void resize(size_t n, const T &fill = T{}) {
    if (n < size_) {
      std::destroy(begin() + n, end());
      size_ = uint32_t(n);
      return;
    }
    reserve(n);
    while (size_ < n) emplace_back(fill);
  }

  friend bool operator==(const InlineVector &a, const InlineVector &b) {
    return a.size_ == b.size_ && std::equal(a.begin(), a.end(), b.begin());
  }
  friend bool operator!=(const InlineVector &a, const InlineVector &b) { return !(a == b); }

private:
  bool onHeap() const { return capacity_ > N; }
  // Moves the elements to a heap block of n (> capacity_).
  void grow(size_t n) {
    T *block = static_cast<T *>(::operator new(n * sizeof(T)));
    std::uninitialized_move(begin(), end(), block);
    std::destroy(begin(), end());
    if (onHeap()) ::operator delete(s_.heap);
    s_.heap = block;
    capacity_ = uint32_t(n);
  }
  void release() {
    clear();
    if (onHeap()) ::operator delete(s_.heap);
    capacity_ = N;
  }
  // Moves o's elements here (this holds none, inline) and leaves o empty.
  void take(InlineVector &o) {
    if (o.onHeap()) {
      s_.heap = o.s_.heap;
      capacity_ = o.capacity_;
      o.capacity_ = N;
    } else {
      std::uninitialized_move(o.begin(), o.end(), reinterpret_cast<T *>(s_.inline_));
      std::destroy(o.begin(), o.end());
      capacity_ = N;
    }
    size_ = o.size_;
    o.size_ = 0;
  }

  // The inline elements are raw bytes, constructed one by one; while the
  // elements are on the heap the same bytes hold the block's address. (The
  // pointer starts null so that no path reads an indeterminate value: GCC
  // cannot see that capacity_ > N implies it was set.)
  union Storage {
    alignas(T) unsigned char inline_[N * sizeof(T)];
    T *heap = nullptr;
  } s_;
  uint32_t size_ = 0, capacity_ = N;
};

} // namespace imagin
