// A vector whose elements never move: they live in segments, the first of
// 16 elements, each next one twice as large up to about a megabyte, then a
// megabyte at a time.
//
// Why: the scene's objects. A loop of 10^6 spheres pushed into a std::vector
// moved every object at each growth (the move constructor and the page
// faults of the new block were a quarter of evaluating spheres_1e5.img), held
// the old block beside the new one while it did, and left up to a third of
// the last one unused. Here nothing is moved, no block is outgrown, and
// what is unused is at most one segment. An element's address is also
// stable while the vector grows.
//
// What the scene's code asks of a std::vector is here (indexing, push and
// emplace at the back, range-for, resize, reserve); not insertion or
// erasure in the middle, nor contiguity (no data()).
#pragma once

#include <bit>
#include <cstddef>
#include <initializer_list>
#include <iterator>
#include <new>
#include <stdexcept>
#include <utility>
#include <vector>

namespace imagin {

template <class T> class SegmentedVector {
  static constexpr size_t kFirstShift = 4;   // the first segment: 16 elements
  // The largest segment: the most elements of a power of two within 1 MiB.
  static constexpr size_t kLastShift = [] {
    size_t shift = kFirstShift;
    while ((sizeof(T) << (shift + 1)) <= (size_t(1) << 20)) ++shift;
    return shift;
  }();
  static constexpr size_t kFirst = size_t(1) << kFirstShift, kLast = size_t(1) << kLastShift;
  // Segments 0 … kRamp-1 double (16 << s elements); from kRamp on, kLast each.
  static constexpr size_t kRamp = kLastShift - kFirstShift + 1;
  static constexpr size_t kRampEnd = kFirst * ((size_t(1) << kRamp) - 1);   // elements in the ramp

public:
  using value_type = T;
  using size_type = size_t;
  using difference_type = std::ptrdiff_t;
  using reference = T &;
  using const_reference = const T &;

  template <bool Const> class Iterator {
    using Owner = std::conditional_t<Const, const SegmentedVector, SegmentedVector>;

  public:
    using iterator_category = std::random_access_iterator_tag;
    using value_type = T;
    using difference_type = std::ptrdiff_t;
    using pointer = std::conditional_t<Const, const T *, T *>;
    using reference = std::conditional_t<Const, const T &, T &>;

    Iterator() = default;
    Iterator(Owner *v, size_t i) : v_(v), i_(i) {}
    operator Iterator<true>() const
      requires(!Const)
    {
      return {v_, i_};
    }

    reference operator*() const { return (*v_)[i_]; }
    pointer operator->() const { return &(*v_)[i_]; }
    reference operator[](difference_type k) const { return (*v_)[size_t(difference_type(i_) + k)]; }
    Iterator &operator++() { return ++i_, *this; }
    Iterator &operator--() { return --i_, *this; }
    Iterator operator++(int) { return {v_, i_++}; }
    Iterator operator--(int) { return {v_, i_--}; }
    Iterator &operator+=(difference_type k) { return i_ = size_t(difference_type(i_) + k), *this; }
    Iterator &operator-=(difference_type k) { return i_ = size_t(difference_type(i_) - k), *this; }
    friend Iterator operator+(Iterator a, difference_type k) { return a += k; }
    friend Iterator operator+(difference_type k, Iterator a) { return a += k; }
    friend Iterator operator-(Iterator a, difference_type k) { return a -= k; }
    friend difference_type operator-(const Iterator &a, const Iterator &b) {
      return difference_type(a.i_) - difference_type(b.i_);
    }
    friend bool operator==(const Iterator &a, const Iterator &b) { return a.i_ == b.i_; }
    friend auto operator<=>(const Iterator &a, const Iterator &b) { return a.i_ <=> b.i_; }

  private:
    Owner *v_ = nullptr;
    size_t i_ = 0;
  };
  using iterator = Iterator<false>;
  using const_iterator = Iterator<true>;

  SegmentedVector() = default;
  SegmentedVector(std::initializer_list<T> values) { append(values.begin(), values.end()); }
  // A vector's elements, moved in.
  explicit SegmentedVector(std::vector<T> values) {
    for (T &v : values) emplace_back(std::move(v));
  }
  SegmentedVector(const SegmentedVector &o) { append(o.begin(), o.end()); }
  SegmentedVector(SegmentedVector &&o) noexcept { swap(o); }
  SegmentedVector &operator=(const SegmentedVector &o) {
    if (this != &o) {
      SegmentedVector copy(o);
      swap(copy);
    }
    return *this;
  }
  SegmentedVector &operator=(SegmentedVector &&o) noexcept {
    if (this != &o) {
      SegmentedVector gone(std::move(o));
      swap(gone);
    }
    return *this;
  }
  SegmentedVector &operator=(std::vector<T> values) {
    SegmentedVector fresh(std::move(values));
    swap(fresh);
    return *this;
  }
  SegmentedVector &operator=(std::initializer_list<T> values) {
    SegmentedVector fresh(values);
    swap(fresh);
    return *this;
  }
  ~SegmentedVector() {
    clear();
    for (size_t s = 0; s < segments_.size(); ++s) release(segments_[s]);
  }

  void swap(SegmentedVector &o) noexcept {
    segments_.swap(o.segments_);
    std::swap(size_, o.size_);
  }

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  // The elements the segments allocated so far hold.
  size_t capacity() const { return capacityOf(segments_.size()); }
  // The largest segment's elements: what capacity() - size() stays below.
  static constexpr size_t segmentLimit() { return kLast; }

  T &operator[](size_t i) {
    const Place p = placeOf(i);
    return segments_[p.segment][p.offset];
  }
  const T &operator[](size_t i) const {
    const Place p = placeOf(i);
    return segments_[p.segment][p.offset];
  }
  T &at(size_t i) { return i < size_ ? (*this)[i] : outOfRange(); }
  const T &at(size_t i) const { return i < size_ ? (*this)[i] : outOfRange(); }
  T &front() { return (*this)[0]; }
  const T &front() const { return (*this)[0]; }
  T &back() { return (*this)[size_ - 1]; }
  const T &back() const { return (*this)[size_ - 1]; }

  iterator begin() { return {this, 0}; }
  iterator end() { return {this, size_}; }
  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, size_}; }

  template <class... Args> T &emplace_back(Args &&...args) {
    if (size_ == capacity()) grow();
    T *at = &(*this)[size_];
    ::new (static_cast<void *>(at)) T(std::forward<Args>(args)...);
    ++size_;
    return *at;
  }
  void push_back(const T &v) { emplace_back(v); }
  void push_back(T &&v) { emplace_back(std::move(v)); }
  void pop_back() {
    --size_;
    (*this)[size_].~T();
  }

  void resize(size_t n) {
    while (size_ > n) pop_back();
    while (size_ < n) emplace_back();
  }
  // Destroys the elements; the segments stay, for what comes next.
  void clear() {
    while (size_ > 0) pop_back();
  }
  // Allocates segments until n elements fit.
  void reserve(size_t n) {
    while (capacity() < n) grow();
  }

private:
  struct Place {
    size_t segment, offset;
  };

  static Place placeOf(size_t i) {
    if (i < kRampEnd) {
      // Segment s starts at kFirst (2^s - 1).
      const size_t s = size_t(std::bit_width(i / kFirst + 1)) - 1;
      return {s, i - kFirst * ((size_t(1) << s) - 1)};
    }
    const size_t j = i - kRampEnd;
    return {kRamp + (j >> kLastShift), j & (kLast - 1)};
  }
  static size_t capacityOf(size_t segments) {
    if (segments <= kRamp) return kFirst * ((size_t(1) << segments) - 1);
    return kRampEnd + (segments - kRamp) * kLast;
  }
  static T *allocate(size_t n) {
    return static_cast<T *>(::operator new(n * sizeof(T), std::align_val_t(alignof(T))));
  }
  static void release(T *p) { ::operator delete(static_cast<void *>(p), std::align_val_t(alignof(T))); }
  [[noreturn]] static T &outOfRange() { throw std::out_of_range("SegmentedVector::at"); }

  void grow() {
    const size_t s = segments_.size();
    segments_.reserve(s + 1);   // so that push_back below cannot throw and leak the segment
    segments_.push_back(allocate(s < kRamp ? kFirst << s : kLast));
  }
  template <class It> void append(It first, It last) {
    for (; first != last; ++first) emplace_back(*first);
  }

  std::vector<T *> segments_;
  size_t size_ = 0;
};

} // namespace imagin
