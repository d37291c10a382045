// Resolves lidar packet stamps onto the run clock (docs/time.md).
// Velodyne stamps are microseconds past the top of the hour: the hour comes from a reference
// clock (the receive time), corrected by +-1 h when the result is more than 30 min away, so
// host-before/after-the-hour and sensor-before/after-the-hour all resolve (no rollover
// counting: a reordered packet never shifts anything by an hour). RoboSense stamps are full
// UTC and pass through. Either way the sensor-minus-receive offset is tracked; when it exceeds
// `max_offset` (sensor not GPS locked, or a wrong host clock) the clock reports "unlocked" and
// maps the sensor's time onto the receive clock (sensor spacing kept, offset tracked). A step of
// the receive clock (sensor stamps running on across it) is absorbed: the receive clock is
// re-anchored, counted in receive_steps, and the resolved times do not step: after the first
// packet the hour comes from the previous sensor time, so this holds for steps of hours too.
#pragma once

#include <cstdint>

#include "lins/common/lidar_types.hpp"
#include "lins/common/time.hpp"
#include "lins/core/clock_offset_estimator.hpp"
#include "lins/core/config.hpp"

namespace lins {

struct LidarTime {
  TimeNs time = 0;     ///< run clock: the packet's first firing
  bool locked = true;  ///< false: sensor clock disagrees with the receive clock (mapped)
  bool valid = true;   ///< false: the stamp was out of range; `time` is the receive time
};

struct LidarClockStats {
  std::uint64_t packets = 0;
  std::uint64_t hour_corrections = 0;  ///< +-1 h applied to the receive clock's hour
  std::uint64_t rollovers = 0;         ///< sensor stamp wrapped past the hour between packets
  std::uint64_t reordered = 0;         ///< resolved time earlier than the latest one
  std::uint64_t unlocked_packets = 0;  ///< packets resolved while not locked
  std::uint64_t lock_changes = 0;      ///< locked <-> unlocked transitions (first packet excluded)
  std::uint64_t clock_steps = 0;       ///< sensor clock steps (GPS lock gained/lost)
  std::uint64_t receive_steps = 0;     ///< receive (host) clock steps, absorbed
  TimeNs receive_correction_ns = 0;    ///< added to receive times: minus the steps' sum
  std::uint64_t invalid_stamps = 0;    ///< us_past_hour >= 3600 s
  TimeNs offset_ns = 0;                ///< latest receive - sensor estimate
};

class LidarClock {
 public:
  static constexpr TimeNs kHalfHour = kNsPerHour / 2;
  /// An invalid stamp takes the receive time only within this of the newest packet's time.
  static constexpr TimeNs kMaxInvalidGapNs = kNsPerSec;

  /// `max_offset_ns`: |receive - sensor| above this = unlocked.
  explicit LidarClock(TimeNs max_offset_ns = 250 * kNsPerMs, const ClockOffsetConfig& offset = {});
  explicit LidarClock(const LidarConfig& config);

  LidarTime resolve(const LidarStamp& stamp, TimeNs receive_time);

  /// The +-30 min rule: microseconds past the hour placed in the hour of `reference` or the
  /// neighbouring one, whichever is nearest to `reference`.
  [[nodiscard]] static TimeNs resolve_hour(std::uint32_t us_past_hour, TimeNs reference) noexcept;

  [[nodiscard]] bool locked() const noexcept { return locked_; }
  [[nodiscard]] const LidarClockStats& stats() const noexcept { return stats_; }

 private:
  TimeNs sensor_time(const LidarStamp& stamp, TimeNs reference, bool& valid);

  TimeNs max_offset_ns_;
  ClockOffsetEstimator offset_;
  bool locked_ = true;
  bool have_last_ = false;
  std::uint32_t last_us_ = 0;
  TimeNs latest_ = 0;
  bool have_sensor_ = false;  ///< a valid stamp was resolved: the next hour comes from it
  TimeNs last_sensor_ = 0;    ///< newest resolved sensor time
  LidarClockStats stats_;
};

}  // namespace lins
