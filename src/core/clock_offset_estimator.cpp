#include "lins/core/clock_offset_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lins {

ClockOffsetEstimator::ClockOffsetEstimator(const ClockOffsetConfig& config) : config_(config) {
  config_.segments = std::clamp<std::uint32_t>(config_.segments, 2, kMaxSegments);
  config_.segment_ns = std::max<TimeNs>(config_.segment_ns, kNsPerMs);
}

void ClockOffsetEstimator::reset() noexcept {
  minima_count_ = 0;
  minima_head_ = 0;
  have_current_ = false;
  have_fit_ = false;
  in_late_run_ = false;
  refining_ = false;
}

void ClockOffsetEstimator::start(TimeNs device, TimeNs offset) noexcept {
  current_ = Minimum{device, offset};
  segment_start_ = device;
  have_current_ = true;
}

ClockOffsetEstimator::Result ClockOffsetEstimator::add(TimeNs device, TimeNs receive) {
  // Device time "ran on" between two observations when it moved by less than a step.
  const TimeNs device_delta = device - last_device_;
  const bool device_continuous =
      have_last_device_ && device_delta <= config_.jump_ns && device_delta >= -config_.jump_ns;
  have_last_device_ = true;
  last_device_ = device;
  const TimeNs observed = receive + correction_ - device;
  if (!have_current_) {
    start(device, observed);
    return Result::kFirst;
  }
  const TimeNs residual = observed - offset_at(device);
  const bool early = residual < -config_.jump_ns;  // latency cannot be negative: a step
  const bool late = residual > config_.jump_ns;
  if (late) {
    if (!in_late_run_) {
      in_late_run_ = true;
      late_run_start_ = device;
      late_run_min_ = residual;
      late_run_continuous_ = true;
    }
    late_run_min_ = std::min(late_run_min_, residual);
    late_run_continuous_ = late_run_continuous_ && device_continuous;
    if (device - late_run_start_ < config_.jump_confirm_ns) {
      return Result::kOutlier;  // a stall delivering a backlog, or a latency spike
    }
  }
  if (early || late) {
    const bool continuous = device_continuous && (!late || late_run_continuous_);
    in_late_run_ = false;
    if (reanchor(device, late ? late_run_min_ : residual, continuous)) {
      return Result::kReceiveStep;
    }
    reset();
    ++resets_;
    start(device, observed);
    return Result::kReset;
  }
  in_late_run_ = false;
  if (refining_) {
    refine(device, residual);
    return Result::kTracking;
  }
  if (device - segment_start_ >= config_.segment_ns) {
    close_segment();
    start(device, observed);
  } else if (observed < current_.offset) {
    current_ = Minimum{device, observed};
  }
  return Result::kTracking;
}

bool ClockOffsetEstimator::reanchor(TimeNs device, TimeNs step, bool device_continuous) noexcept {
  if (!device_continuous) {
    return false;  // the device clock jumped (or the stream paused across the step): start over
  }
  correction_ -= step;
  ++receive_steps_;
  // `step` holds this observation's latency excess (early) or the late run's lowest; the next
  // segment's lowest residual takes it out. Until then the mapping is the prediction.
  refining_ = true;
  refine_end_ = device + config_.segment_ns;
  refine_min_ = 0;
  return true;
}

void ClockOffsetEstimator::refine(TimeNs device, TimeNs residual) noexcept {
  refine_min_ = std::min(refine_min_, residual);
  if (device - refine_end_ >= 0) {
    correction_ -= refine_min_;
    refining_ = false;
  }
}

void ClockOffsetEstimator::close_segment() noexcept {
  const std::size_t cap = config_.segments;
  if (minima_count_ < cap) {
    minima_[(minima_head_ + minima_count_) % cap] = current_;
    ++minima_count_;
  } else {
    minima_[minima_head_] = current_;
    minima_head_ = (minima_head_ + 1) % cap;
  }
  refit();
}

void ClockOffsetEstimator::refit() noexcept {
  const std::size_t cap = config_.segments;
  const Minimum& first = minima_[minima_head_];
  fit_t0_ = first.device;
  fit_o0_ = first.offset;
  if (minima_count_ < 2) {  // one closed segment: a constant through its minimum
    fit_offset_ = 0.0;
    fit_drift_ = 0.0;
    have_fit_ = true;
    return;
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < minima_count_; ++i) {
    const Minimum& m = minima_[(minima_head_ + i) % cap];
    const double x = static_cast<double>(m.device - fit_t0_);
    const double y = static_cast<double>(m.offset - fit_o0_);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double n = static_cast<double>(minima_count_);
  const double den = n * sxx - sx * sx;
  double slope = den > 0 ? (n * sxy - sx * sy) / den : 0.0;
  slope = std::clamp(slope, -kMaxDrift, kMaxDrift);
  // Lower the line onto the lowest minimum: observations bound the offset from above.
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < minima_count_; ++i) {
    const Minimum& m = minima_[(minima_head_ + i) % cap];
    const double x = static_cast<double>(m.device - fit_t0_);
    lowest = std::min(lowest, static_cast<double>(m.offset - fit_o0_) - slope * x);
  }
  fit_drift_ = slope;
  fit_offset_ = lowest;
  have_fit_ = true;
}

TimeNs ClockOffsetEstimator::line_at(TimeNs device) const noexcept {
  // Integer base + small double correction: offsets can be ~1e18 ns (unsynchronised clocks).
  return fit_o0_ + std::llround(fit_offset_ + fit_drift_ * static_cast<double>(device - fit_t0_));
}

TimeNs ClockOffsetEstimator::offset_at(TimeNs device) const {
  if (!have_current_) {
    return 0;
  }
  // The open segment's minimum, carried to `device` with the drift, bounds the offset.
  TimeNs estimate =
      current_.offset + std::llround(drift() * static_cast<double>(device - current_.device));
  if (have_fit_) {
    estimate = std::min(estimate, line_at(device));
  }
  return estimate;
}

}  // namespace lins
