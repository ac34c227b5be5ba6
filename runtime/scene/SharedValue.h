// A value of a scene record kept out of line: the records that carry T's
// default value hold a null pointer, and copies of a record share one stored
// value.
//
// Why: an object's world transform (192 bytes) and material (144 bytes), and
// a texture layer's transform, were inline in every record. In a scene built
// by a loop most of them are the identity or the default material. 10^5
// spheres held 154 MB of records, and the kernel's zeroing of those pages was
// half of the command's start. Out of line, the default costs 16 bytes, and
// the converter (SceneConvert.h) stores one copy of a value repeated object
// after object.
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

#include <cstring>
#include <memory>
#include <type_traits>

namespace imagin {

template <class T> class SharedValue {
  static_assert(std::is_trivially_copyable_v<T>, "compared and stored by its bytes");

public:
  SharedValue() = default;
  SharedValue(const T &value) { *this = value; }
  // Shares `value` with whoever else holds it (null: the default).
  explicit SharedValue(std::shared_ptr<T> value) : stored_(std::move(value)) {
    if (stored_ && isDefaultValue(*stored_)) stored_.reset();
  }

  SharedValue &operator=(const T &value) {
    if (isDefaultValue(value)) stored_.reset();
    else stored_ = std::make_shared<T>(value);
    return *this;
  }

  const T &get() const { return stored_ ? *stored_ : defaultValue(); }
  operator const T &() const { return get(); }
  const T *operator->() const { return &get(); }
  const T &operator*() const { return get(); }

  // A value this record alone holds, to change in place.
  T &edit() {
    if (!stored_) stored_ = std::make_shared<T>(defaultValue());
    else if (stored_.use_count() > 1) stored_ = std::make_shared<T>(*stored_);
    return *stored_;
  }

  // True when nothing is stored: the value is T's default (bitwise).
  bool holdsDefault() const { return !stored_ || isDefaultValue(*stored_); }
  // The stored value, to share with another record (null: the default).
  const std::shared_ptr<T> &shared() const { return stored_; }

  static const T &defaultValue() {
    static const T value{};
    return value;
  }
  static bool isDefaultValue(const T &value) { return std::memcmp(&value, &defaultValue(), sizeof(T)) == 0; }

private:
  std::shared_ptr<T> stored_;
};

// Stores a value repeated record after record once: a new value is compared,
// bit for bit, with the last few distinct ones stored, and shares the one it
// equals. (A loop that gives each of 10^5 spheres the same material gets one.)
template <class T> class SharedValueInterner {
public:
  SharedValue<T> operator()(const T &value) {
    if (SharedValue<T>::isDefaultValue(value)) return {};
    for (const std::shared_ptr<T> &p : recent_)
      if (p && std::memcmp(p.get(), &value, sizeof(T)) == 0) return SharedValue<T>(p);
    std::shared_ptr<T> p = std::make_shared<T>(value);
    recent_[next_] = p;
    next_ = (next_ + 1) % kRecent;
    return SharedValue<T>(std::move(p));
  }

private:
  static constexpr int kRecent = 8;
  std::shared_ptr<T> recent_[kRecent];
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

  T &edit() {
    if (!stored_) stored_ = std::make_shared<T>();
    else if (stored_.use_count() > 1) stored_ = std::make_shared<T>(*stored_);
    return *stored_;
  }
  OutOfLine &operator=(T value) {
    stored_ = std::make_shared<T>(std::move(value));
    return *this;
  }

  // True when nothing is stored (the value is T's default).
  bool empty() const { return !stored_; }

  static const T &defaultValue() {
    static const T value{};
    return value;
  }

private:
  std::shared_ptr<T> stored_;
};

} // namespace imagin
