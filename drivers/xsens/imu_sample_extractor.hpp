// ImuSampleExtractor: decoded MTData2 messages -> lins::ImuSample (accel + gyro in the sensor
// frame) with the PacketCounter unwrapped and lost messages counted (wire-formats.md §3.9,
// §4.3 items 9-10). Time resolution is not done here: the caller passes the run-clock time.
#pragma once

#include <cstdint>
#include <optional>

#include "drivers/xsens/mtdata2_decoder.hpp"
#include "lins/common/imu_types.hpp"

namespace lins::xsens {

/// Unwraps a 16-bit counter with the SDK's half-range rule: a difference below -32768 is a
/// forward wrap. The first value starts the count.
class PacketCounterUnwrapper {
 public:
  std::uint64_t unwrap(std::uint16_t counter) noexcept;
  /// Difference of the last unwrap to the one before (0 before two values were seen).
  [[nodiscard]] std::int64_t last_step() const noexcept { return last_step_; }

 private:
  bool started_ = false;
  std::uint64_t value_ = 0;
  std::int64_t last_step_ = 0;
};

/// Unwraps SampleTimeFine (uint32 ticks of 0.1 ms, wraps after ~4.97 days) to 64 bits.
class SampleTimeUnwrapper {
 public:
  std::int64_t unwrap(std::uint32_t ticks) noexcept;

 private:
  bool started_ = false;
  std::uint32_t last_ = 0;
  std::int64_t value_ = 0;
};

struct ImuExtractorStats {
  std::uint64_t messages = 0;         ///< MTData2 messages seen
  std::uint64_t imu_samples = 0;      ///< with Acceleration and RateOfTurn
  std::uint64_t without_imu = 0;      ///< e.g. GNSS-only messages
  std::uint64_t lost_messages = 0;    ///< PacketCounter gaps (missing counter values)
  std::uint64_t counter_repeats = 0;  ///< same or older counter (duplicates / reordering)
};

class ImuSampleExtractor {
 public:
  /// The sample of `m` stamped `time` (run clock), or nullopt when `m` lacks Acceleration or
  /// RateOfTurn. Counters advance for every message.
  std::optional<ImuSample> process(const MtData2Message& m, TimeNs time) noexcept;

  /// Unwrapped SampleTimeFine of the last message that had one (0.1 ms ticks).
  [[nodiscard]] std::int64_t last_sample_time_ticks() const noexcept { return last_ticks_; }
  [[nodiscard]] const ImuExtractorStats& stats() const noexcept { return stats_; }

 private:
  PacketCounterUnwrapper counter_;
  SampleTimeUnwrapper time_;
  std::int64_t last_ticks_ = 0;
  std::uint64_t last_counter_ = 0;
  ImuExtractorStats stats_;
};

}  // namespace lins::xsens
