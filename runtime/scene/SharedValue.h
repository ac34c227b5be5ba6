// A value of a scene record kept out of line: the records that carry T's
// default value hold a null pointer, and copies of a record share one stored
// value.
//
// Why: an object's world transform (192 bytes) and material (144 bytes), and
// a texture layer's transform, were inline in every record. In a scene built
// by a loop most of them are the identity or the default material. 10^5
// spheres held 154 MB of records, and the kernel's zeroing of those pages was
// half of the command's start. Out of line, the default costs 8 bytes (a
// null CountedPtr), and the converter (SceneConvert.h) stores one copy of a
// value repeated object after object.
//
// "Default" is bit for bit: a transform that differs from the identity only
// in the sign of a zero is stored, so what is read back is exactly what was
// written. Reading returns a reference to the stored value (or to the one
// default instance), stable for the life of the record: the renderer's leaves
// keep such references.
//
// Writing: assign a T, or edit() for a change in place (the value is copied
// first if another record shares it). Records are built on one thread.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

namespace imagin {

// The pointer the out-of-line values are held by: a count and the value in
// one block, 8 bytes a holder. (std::shared_ptr is 16: five of them were 80
// bytes of a sphere's 280 in a loop's scene.) The count is atomic, since
// frames of an animation copy records on several threads.
template <class T> class CountedPtr {
  struct Block {
    template <class... A> explicit Block(A &&...args) : value(std::forward<A>(args)...) {}
    std::atomic<uint32_t> count{1};
    T value;
  };

public:
  CountedPtr() = default;
  CountedPtr(std::nullptr_t) {}
  template <class... A> static CountedPtr make(A &&...args) {
    CountedPtr p;
    p.block_ = new Block(std::forward<A>(args)...);
    return p;
  }
  CountedPtr(const CountedPtr &o) : block_(o.block_) {
    if (block_) block_->count.fetch_add(1, std::memory_order_relaxed);
  }
  CountedPtr(CountedPtr &&o) noexcept : block_(std::exchange(o.block_, nullptr)) {}
  CountedPtr &operator=(CountedPtr o) noexcept {
    std::swap(block_, o.block_);
    return *this;
  }
  ~CountedPtr() { reset(); }

  void reset() {
    if (block_ && block_->count.fetch_sub(1, std::memory_order_acq_rel) == 1) delete block_;
    block_ = nullptr;
  }
  T *get() const { return block_ ? &block_->value : nullptr; }
  T &operator*() const { return block_->value; }
  T *operator->() const { return &block_->value; }
  explicit operator bool() const { return block_ != nullptr; }
  // How many holders share the value (0: none is held).
  uint32_t use_count() const { return block_ ? block_->count.load(std::memory_order_acquire) : 0; }
  // The value this holder alone holds, to change in place: a copy of
  // `initial` when none is held, a copy of the shared one when it is shared.
  T &unshared(const T &initial) {
    if (!block_) *this = make(initial);
    else if (use_count() > 1) *this = make(block_->value);
    return block_->value;
  }

  friend bool operator==(const CountedPtr &a, const CountedPtr &b) { return a.block_ == b.block_; }
  friend bool operator!=(const CountedPtr &a, const CountedPtr &b) { return a.block_ != b.block_; }
  friend bool operator==(const CountedPtr &a, std::nullptr_t) { return a.block_ == nullptr; }
  friend bool operator!=(const CountedPtr &a, std::nullptr_t) { return a.block_ != nullptr; }

private:
  Block *block_ = nullptr;
};

template <class T> class SharedValue {
  static_assert(std::is_trivially_copyable_v<T>, "compared and stored by its bytes");

public:
  SharedValue() = default;
  SharedValue(const T &value) { *this = value; }
  // Shares `value` with whoever else holds it (null: the default).
  explicit SharedValue(CountedPtr<T> value) : stored_(std::move(value)) {
    if (stored_ && isDefaultValue(*stored_)) stored_.reset();
  }

  SharedValue &operator=(const T &value) {
    if (isDefaultValue(value)) stored_.reset();
    else stored_ = CountedPtr<T>::make(value);
    return *this;
  }

  const T &get() const { return stored_ ? *stored_ : defaultValue(); }
  operator const T &() const { return get(); }
  const T *operator->() const { return &get(); }
  const T &operator*() const { return get(); }

  // A value this record alone holds, to change in place.
  T &edit() { return stored_.unshared(defaultValue()); }

  // True when nothing is stored: the value is T's default (bitwise).
  bool holdsDefault() const { return !stored_ || isDefaultValue(*stored_); }
  // The stored value, to share with another record (null: the default).
  const CountedPtr<T> &shared() const { return stored_; }

  static const T &defaultValue() {
    static const T value{};
    return value;
  }
  static bool isDefaultValue(const T &value) { return std::memcmp(&value, &defaultValue(), sizeof(T)) == 0; }

private:
  CountedPtr<T> stored_;
};

// Stores a value repeated record after record once: a new value is compared,
// bit for bit, with the last few distinct ones stored, and shares the one it
// equals. (A loop that gives each of 10^5 spheres the same material gets one.)
template <class T> class SharedValueInterner {
public:
  SharedValue<T> operator()(const T &value) {
    if (SharedValue<T>::isDefaultValue(value)) return {};
    for (const CountedPtr<T> &p : recent_)
      if (p && std::memcmp(p.get(), &value, sizeof(T)) == 0) return SharedValue<T>(p);
    CountedPtr<T> p = CountedPtr<T>::make(value);
    recent_[next_] = p;
    next_ = (next_ + 1) % kRecent;
    return SharedValue<T>(std::move(p));
  }

private:
  static constexpr int kRecent = 8;
  CountedPtr<T> recent_[kRecent];
  int next_ = 0;
};

// The same for a record's rarely used part of any type (strings, vectors): a
// null pointer while it is default-constructed, shared by copies of the
// record, copied on the first edit() of a shared one. Nothing compares it:
// assigning or editing stores it, even when the result equals the default.
template <class T> class OutOfLine {
public:
  OutOfLine() = default;

  const T &get() const { return stored_ ? *stored_ : defaultValue(); }
  const T *operator->() const { return &get(); }
  const T &operator*() const { return get(); }

  T &edit() { return stored_.unshared(defaultValue()); }
  OutOfLine &operator=(T value) {
    stored_ = CountedPtr<T>::make(std::move(value));
    return *this;
  }

  // True when nothing is stored (the value is T's default).
  bool empty() const { return !stored_; }

  static const T &defaultValue() {
    static const T value{};
    return value;
  }

private:
  CountedPtr<T> stored_;
};

} // namespace imagin
