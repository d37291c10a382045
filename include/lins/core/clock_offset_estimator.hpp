// Online estimate of (receive clock - device clock) from pairs (device time, receive time).
// Each observation o = receive - device = offset(t) + latency, latency >= 0 and jittery, so the
// lower envelope of o is the offset. We keep the minimum of o per segment of device time, fit a
// line through the last N segment minima (least-squares slope = drift, for +-15 ppm oscillators;
// the line is then lowered onto the lowest minimum) and never report more than the current
// segment's minimum allows. A step of the observations is attributed to the receive clock when
// device time ran on continuously across it (NTP stepping the host): the receive clock is then
// re-anchored (a correction added to every later receive time, refined over one segment) and the
// history kept, so the mapping never steps; otherwise (the device clock jumped) the history is
// cleared. Fixed-size state, no allocation. docs/time.md has the bounds.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "lins/common/time.hpp"

namespace lins {

struct ClockOffsetConfig {
  TimeNs segment_ns = kNsPerSec;    ///< one minimum per segment of device time
  std::uint32_t segments = 16;      ///< minima in the fit (<= ClockOffsetEstimator::kMaxSegments)
  TimeNs jump_ns = 500 * kNsPerMs;  ///< |observation - prediction| beyond this is a clock step
  TimeNs jump_confirm_ns = kNsPerSec;  ///< late (positive) outliers must persist this long (device
                                       ///< time) to be a step: shorter runs are stalls or bursts
};

class ClockOffsetEstimator {
 public:
  static constexpr std::size_t kMaxSegments = 64;
  static constexpr double kMaxDrift = 500e-6;  ///< slopes are clamped to +-500 ppm

  enum class Result : std::uint8_t {
    kFirst,     ///< first observation after construction / reset()
    kTracking,  ///< used
    kOutlier,   ///< far above the prediction (latency spike?) and not used (yet)
    kReset,     ///< the device clock stepped: history cleared, restarted from this observation
    kReceiveStep,  ///< the receive clock stepped: re-anchored (receive_correction()), history kept
  };

  explicit ClockOffsetEstimator(const ClockOffsetConfig& config = {});

  Result add(TimeNs device, TimeNs receive);

  /// Estimated receive - device at device time `device` (0 before the first observation).
  [[nodiscard]] TimeNs offset_at(TimeNs device) const;
  /// Device time mapped onto the receive clock.
  [[nodiscard]] TimeNs map(TimeNs device) const { return device + offset_at(device); }
  /// d(offset)/d(device time): +15e-6 = the device clock runs 15 ppm slow.
  [[nodiscard]] double drift() const noexcept { return have_fit_ ? fit_drift_ : 0.0; }
  [[nodiscard]] bool initialised() const noexcept { return have_current_; }
  [[nodiscard]] std::uint64_t resets() const noexcept { return resets_; }
  [[nodiscard]] std::uint64_t receive_steps() const noexcept { return receive_steps_; }
  /// Added to every receive time: minus the sum of the receive clock's steps so far. The mapping
  /// and offset_at() are on this corrected receive clock (the run clock).
  [[nodiscard]] TimeNs receive_correction() const noexcept { return correction_; }

  /// Clears the history (device reset); the receive correction is kept (the run clock goes on).
  void reset() noexcept;

 private:
  struct Minimum {
    TimeNs device = 0;
    TimeNs offset = 0;
  };

  void start(TimeNs device, TimeNs offset) noexcept;
  /// A step confirmed at `device`; `step` = observation minus prediction. True: re-anchored.
  bool reanchor(TimeNs device, TimeNs step, bool device_continuous) noexcept;
  /// While refining a re-anchor: tracks the lowest residual, applies it at the segment's end.
  void refine(TimeNs device, TimeNs residual) noexcept;
  void close_segment() noexcept;
  void refit() noexcept;
  [[nodiscard]] TimeNs line_at(TimeNs device) const noexcept;

  ClockOffsetConfig config_;
  std::array<Minimum, kMaxSegments> minima_{};
  std::size_t minima_count_ = 0;
  std::size_t minima_head_ = 0;  ///< index of the oldest
  Minimum current_{};            ///< minimum of the open segment
  TimeNs segment_start_ = 0;
  bool have_current_ = false;
  bool have_fit_ = false;
  TimeNs fit_t0_ = 0;
  TimeNs fit_o0_ = 0;
  double fit_offset_ = 0.0;  ///< ns relative to fit_o0_ at fit_t0_
  double fit_drift_ = 0.0;
  bool in_late_run_ = false;
  bool late_run_continuous_ = true;  ///< device time continuous throughout the late run
  TimeNs late_run_start_ = 0;
  TimeNs late_run_min_ = 0;  ///< lowest residual of the late run (the step's estimate)
  bool have_last_device_ = false;
  TimeNs last_device_ = 0;
  TimeNs correction_ = 0;
  bool refining_ = false;
  TimeNs refine_end_ = 0;
  TimeNs refine_min_ = 0;
  std::uint64_t resets_ = 0;
  std::uint64_t receive_steps_ = 0;
};

}  // namespace lins
