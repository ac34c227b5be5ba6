// A std::vector held through one pointer, null while empty: 8 bytes in a
// record that usually has no elements, where a std::vector takes 24.
//
// Why: an object's composite children and bumps layers are empty on all but a
// few objects, and a loop's 10^6 spheres paid 48 bytes each for the two empty
// headers (a tenth of the field's peak through the scene file). Readers that
// want the vector itself get it (`get()`, or the conversion): an empty one is
// shared.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <memory>
#include <utility>
#include <vector>

namespace imagin {

template <class T> class HeapVector {
public:
  using value_type = T;
  using iterator = T *;
  using const_iterator = const T *;

  HeapVector() = default;
  HeapVector(std::initializer_list<T> values) { assign(std::vector<T>(values)); }
  HeapVector(std::vector<T> values) { assign(std::move(values)); }
  HeapVector(const HeapVector &o) { if (!o.empty()) v_ = std::make_unique<std::vector<T>>(*o.v_); }
  HeapVector(HeapVector &&) noexcept = default;
  HeapVector &operator=(const HeapVector &o) {
    if (this != &o) *this = HeapVector(o);
    return *this;
  }
  HeapVector &operator=(HeapVector &&) noexcept = default;
  HeapVector &operator=(std::vector<T> values) {
    assign(std::move(values));
    return *this;
  }
  HeapVector &operator=(std::initializer_list<T> values) {
    assign(std::vector<T>(values));
    return *this;
  }

  // The elements as a vector (a shared empty one while there are none).
  const std::vector<T> &get() const { return v_ ? *v_ : none(); }
  operator const std::vector<T> &() const { return get(); }

  size_t size() const { return v_ ? v_->size() : 0; }
  bool empty() const { return size() == 0; }
  T *begin() { return v_ ? v_->data() : nullptr; }
  T *end() { return begin() + size(); }
  const T *begin() const { return v_ ? v_->data() : nullptr; }
  const T *end() const { return begin() + size(); }
  T &operator[](size_t i) { return (*v_)[i]; }
  const T &operator[](size_t i) const { return (*v_)[i]; }
  const T &at(size_t i) const { return get().at(i); }
  T &front() { return v_->front(); }
  const T &front() const { return v_->front(); }
  T &back() { return v_->back(); }
  const T &back() const { return v_->back(); }

  void push_back(const T &x) { vec().push_back(x); }
  void push_back(T &&x) { vec().push_back(std::move(x)); }
  template <class... Args> T &emplace_back(Args &&...args) { return vec().emplace_back(std::forward<Args>(args)...); }
  void reserve(size_t n) {
    if (n > 0) vec().reserve(n);
  }
  void clear() { v_.reset(); }
  void shrink_to_fit() {
    if (v_ && v_->empty()) v_.reset();
    else if (v_) v_->shrink_to_fit();
  }

  bool operator==(const HeapVector &o) const { return get() == o.get(); }

private:
  void assign(std::vector<T> values) {
    if (values.empty()) v_.reset();
    else v_ = std::make_unique<std::vector<T>>(std::move(values));
  }
  std::vector<T> &vec() {
    if (!v_) v_ = std::make_unique<std::vector<T>>();
    return *v_;
  }
  static const std::vector<T> &none() {
    static const std::vector<T> empty;
    return empty;
  }

  std::unique_ptr<std::vector<T>> v_;
};

} // namespace imagin
