// Fixed-capacity FIFO of IMU samples (allocated once): the estimator's samples between scans and
// the output predictor's samples since the last estimate.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lins/common/imu_types.hpp"

namespace lins::nav {

class ImuRing {
 public:
  explicit ImuRing(std::size_t capacity) : buf_(capacity > 0 ? capacity : 1) {}

  /// Appends; when full the oldest sample is dropped (and counted).
  void push(const ImuSample& s) noexcept {
    if (size_ == buf_.size()) {
      pop();
      ++overflows_;
    }
    buf_[(head_ + size_) % buf_.size()] = s;
    ++size_;
  }
  void pop() noexcept {
    if (size_ == 0) return;
    head_ = (head_ + 1) % buf_.size();
    --size_;
  }
  [[nodiscard]] const ImuSample& front() const noexcept { return buf_[head_]; }
  [[nodiscard]] const ImuSample& back() const noexcept {
    return buf_[(head_ + size_ - 1) % buf_.size()];
  }
  [[nodiscard]] const ImuSample& operator[](std::size_t i) const noexcept {
    return buf_[(head_ + i) % buf_.size()];
  }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] bool empty() const noexcept { return size_ == 0; }
  [[nodiscard]] std::uint64_t overflows() const noexcept { return overflows_; }

 private:
  std::vector<ImuSample> buf_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  std::uint64_t overflows_ = 0;
};

}  // namespace lins::nav
