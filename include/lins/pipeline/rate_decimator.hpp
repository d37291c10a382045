// Decimates the IMU-rate pose stream to a configured rate from the samples' own timestamps
// (never the wall clock), so a replay sends exactly the same messages every time.
#pragma once

#include <cmath>
#include <cstdint>

#include "lins/common/time.hpp"

namespace lins::pipeline {

/// rate_hz 0: every sample. Otherwise a sample is due when its time reaches the next slot;
/// slots are evenly spaced by 1 / rate_hz from the first due sample, so the mean rate is the
/// configured one (each message is at most one IMU period late for its slot). A gap longer than
/// one period, or time going backwards, restarts the slots at the sample.
class RateDecimator {
 public:
  explicit RateDecimator(double rate_hz) noexcept
      : period_(rate_hz > 0.0 ? static_cast<TimeNs>(std::llround(1e9 / rate_hz)) : 0) {}

  [[nodiscard]] bool due(TimeNs t) noexcept {
    if (period_ == 0) return true;
    if (started_ && t >= next_ - period_ && t < next_) return false;
    const bool in_step = started_ && t >= next_ && t - next_ < period_;
    next_ = in_step ? next_ + period_ : t + period_;
    started_ = true;
    return true;
  }
  [[nodiscard]] TimeNs period() const noexcept { return period_; }

 private:
  TimeNs period_;
  TimeNs next_ = 0;
  bool started_ = false;
};

}  // namespace lins::pipeline
