// A vector whose capacity is fixed at construction: push_back never allocates (it refuses and
// counts when full), clear() keeps the storage. Used for every per-scan buffer of the estimator.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace lins::estimator {

template <typename T>
class FixedVector {
 public:
  FixedVector() = default;
  explicit FixedVector(std::size_t capacity) : data_(capacity) {}

  void reset_capacity(std::size_t capacity) {
    data_.assign(capacity, T{});
    size_ = 0;
  }
  /// Appends; returns false (and counts an overflow) when full.
  bool push_back(const T& v) noexcept {
    if (size_ >= data_.size()) {
      ++overflows_;
      return false;
    }
    data_[size_++] = v;
    return true;
  }
  void clear() noexcept { size_ = 0; }
  void resize(std::size_t n) noexcept { size_ = n <= data_.size() ? n : data_.size(); }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] std::size_t capacity() const noexcept { return data_.size(); }
  [[nodiscard]] bool empty() const noexcept { return size_ == 0; }
  [[nodiscard]] std::uint64_t overflows() const noexcept { return overflows_; }
  T& operator[](std::size_t i) noexcept { return data_[i]; }
  const T& operator[](std::size_t i) const noexcept { return data_[i]; }
  T* begin() noexcept { return data_.data(); }
  T* end() noexcept { return data_.data() + size_; }
  const T* begin() const noexcept { return data_.data(); }
  const T* end() const noexcept { return data_.data() + size_; }
  [[nodiscard]] std::span<const T> span() const noexcept { return {data_.data(), size_}; }
  [[nodiscard]] std::span<T> span() noexcept { return {data_.data(), size_}; }

 private:
  std::vector<T> data_;
  std::size_t size_ = 0;
  std::uint64_t overflows_ = 0;
};

}  // namespace lins::estimator
