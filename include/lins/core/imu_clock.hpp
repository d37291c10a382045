// Resolves IMU sample times onto the run clock (docs/time.md):
//  1. UtcTime when sent and valid (flags & 0x04) -> UTC;
//  2. else SampleTimeFine (10 kHz ticks, uint32, unwrapped here) mapped onto the receive clock by
//     a ClockOffsetEstimator (minimum of receive - device per segment, drift fit);
//  3. logs without receive times (raw .mtb): SampleTimeFine anchored at a given time (the first
//     lidar time) with set_replay_anchor();
//  4. neither SampleTimeFine nor UtcTime: the receive time itself.
// Device resets (SampleTimeFine jumping back, or the offset stepping) re-initialise the mapping
// and are reported. A step of the receive clock alone (SampleTimeFine running on) is absorbed by
// re-anchoring the receive clock (receive_steps): the mapped times do not step. Inputs are plain
// scalars; no dependency on the Xsens decoder.
#pragma once

#include <cstdint>
#include <optional>

#include "lins/common/time.hpp"
#include "lins/core/clock_offset_estimator.hpp"
#include "lins/core/config.hpp"

namespace lins {

/// UtcTime "valid UTC" flag bit (MTData2 0x1010 flags byte).
inline constexpr std::uint8_t kUtcValidFlag = 0x04;
/// SampleTimeFine tick.
inline constexpr TimeNs kSampleTimeFineTickNs = 100'000;

/// The time fields a decoded MTData2 message may carry.
struct ImuTimeFields {
  std::optional<TimeNs> utc_ns;                   ///< UtcTime as ns since the epoch, if sent
  std::uint8_t utc_flags = 0;                     ///< UtcTime flags byte
  std::optional<std::uint32_t> sample_time_fine;  ///< SampleTimeFine, if sent
};

enum class ImuTimeSource : std::uint8_t { kUtc, kSampleTimeFine, kAnchored, kReceive };

struct ImuTime {
  TimeNs time = 0;
  ImuTimeSource source = ImuTimeSource::kReceive;
  bool reset = false;  ///< the device clock was re-initialised at this sample
};

struct ImuClockStats {
  std::uint64_t samples = 0;
  std::uint64_t utc_samples = 0;
  std::uint64_t mapped_samples = 0;    ///< SampleTimeFine mapped onto the receive clock
  std::uint64_t anchored_samples = 0;  ///< SampleTimeFine anchored (no receive times)
  std::uint64_t receive_samples = 0;   ///< stamped with the receive time
  std::uint64_t untimed_samples = 0;   ///< nothing to time them with (returned nullopt)
  std::uint64_t wraps = 0;             ///< SampleTimeFine uint32 wraps
  std::uint64_t reordered = 0;         ///< SampleTimeFine slightly behind the latest
  std::uint64_t resets = 0;            ///< device resets / device clock steps
  std::uint64_t receive_steps = 0;     ///< receive (host) clock steps, absorbed
  TimeNs receive_correction_ns = 0;    ///< added to receive times: minus the steps' sum
  std::uint64_t source_changes = 0;
  TimeNs offset_ns = 0;  ///< latest receive - device estimate
  double drift = 0.0;    ///< latest drift estimate (1e-6 = 1 ppm)
};

class ImuClock {
 public:
  /// A backwards SampleTimeFine step up to this is reordering; more is a device reset.
  static constexpr TimeNs kReorderTolerance = 100 * kNsPerMs;

  explicit ImuClock(const ClockOffsetConfig& offset = {}, double rate_hz = 400.0);
  explicit ImuClock(const ImuConfig& config);

  /// `receive_time`: nullopt for logs without receive times (then set_replay_anchor first).
  /// Returns nullopt when the sample cannot be timed (counted in untimed_samples).
  std::optional<ImuTime> resolve(const ImuTimeFields& fields, std::optional<TimeNs> receive_time);

  /// For logs without receive times: the first SampleTimeFine maps to `anchor`.
  void set_replay_anchor(TimeNs anchor) noexcept;

  [[nodiscard]] const ImuClockStats& stats() const noexcept { return stats_; }
  [[nodiscard]] const ClockOffsetEstimator& estimator() const noexcept { return offset_; }

 private:
  /// Unwrapped device time in ns; sets `reset` when the counter jumped back.
  TimeNs unwrap(std::uint32_t stf, bool& reset);
  std::optional<ImuTime> from_sample_time(TimeNs device, bool reset,
                                          std::optional<TimeNs> receive_time);
  void count_source(ImuTimeSource s);

  ClockOffsetEstimator offset_;
  TimeNs period_ns_;
  bool have_stf_ = false;
  std::uint32_t last_stf_ = 0;
  std::int64_t ticks_ = 0;  ///< unwrapped ticks of last_stf_
  std::optional<TimeNs> anchor_;
  std::optional<TimeNs> anchor_device_;
  TimeNs last_time_ = 0;
  bool have_source_ = false;
  ImuTimeSource last_source_ = ImuTimeSource::kReceive;
  ImuClockStats stats_;
};

}  // namespace lins
