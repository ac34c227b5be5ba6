// A vector of plain values for scene records: up to N elements live inside
// the record, more on the heap, with 8 bytes of bookkeeping.
//
// Why: an object's points and scalars were std::vectors, 24 bytes of header
// each plus a heap block of at least 32 bytes for a sphere's one centre and
// one radius. At 10^6 spheres those blocks and headers were 112 MB of a 0.66
// GB scene. Here a sphere's centre and radius sit in the record.
//
// Unlike SmallVector (runtime/shapes), which is per-ray scratch, this one is
// packed (the inline elements share their bytes with the heap pointer) and
// compares by value.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <stdexcept>
#include <type_traits>

namespace imagin {

template <class T, uint32_t N> class InlineVector {
  static_assert(std::is_trivially_copyable_v<T>, "InlineVector holds plain values only");
  static_assert(N >= 1, "at least one element inline");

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

  void assign(const T *first, const T *last) {
    size_t n = size_t(last - first);
    // `first` may point into this vector: copy before any heap block goes.
    if (n > capacity_) {
      T *grown = new T[n];
      std::copy(first, last, grown);
      release();
      s_.heap_ = grown;
      capacity_ = uint32_t(n);
    } else {
      std::copy(first, last, data());
    }
    size_ = uint32_t(n);
  }

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  size_t capacity() const { return capacity_; }
  T *data() { return onHeap() ? s_.heap_ : s_.inline_; }
  const T *data() const { return onHeap() ? s_.heap_ : s_.inline_; }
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

  void clear() { size_ = 0; }
  void push_back(const T &v) {
    if (size_ == capacity_) {
      T copy = v;   // v may be an element of this vector
      reserve(size_t(capacity_) * 2);
      data()[size_++] = copy;
      return;
    }
    data()[size_++] = v;
  }
  void reserve(size_t n) {
    if (n <= capacity_) return;
    T *grown = new T[n];
    std::copy(begin(), end(), grown);
    release();
    s_.heap_ = grown;
    capacity_ = uint32_t(n);
  }
  void resize(size_t n, const T &fill = T{}) {
    reserve(n);
    for (size_t i = size_; i < n; ++i) data()[i] = fill;
    size_ = uint32_t(n);
  }

  friend bool operator==(const InlineVector &a, const InlineVector &b) {
    return a.size_ == b.size_ && std::equal(a.begin(), a.end(), b.begin());
  }
  friend bool operator!=(const InlineVector &a, const InlineVector &b) { return !(a == b); }

private:
  bool onHeap() const { return capacity_ > N; }
  void release() {
    if (onHeap()) delete[] s_.heap_;
    capacity_ = N;
  }
  // Moves o's elements here (this holds nothing) and leaves o empty.
  void take(InlineVector &o) {
    if (o.onHeap()) {
      s_.heap_ = o.s_.heap_;
      capacity_ = o.capacity_;
      o.capacity_ = N;
    } else {
      std::memcpy(static_cast<void *>(s_.inline_), o.s_.inline_, sizeof(T) * o.size_);
      capacity_ = N;
    }
    size_ = o.size_;
    o.size_ = 0;
  }

  // A named union: T's own constructor (Vec3 zeroes itself) would otherwise
  // delete the default one. Elements past size_ are never read.
  union Storage {
    Storage() {}
    T inline_[N];
    T *heap_;
  } s_;
  uint32_t size_ = 0, capacity_ = N;
};

} // namespace imagin
