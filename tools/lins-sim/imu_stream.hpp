// The MTi's serial output: one MTData2 frame per sample (PacketCounter, SampleTimeFine,
// UtcTime with the valid-UTC flag, StatusWord, Acceleration, RateOfTurn as float32) and the
// time each frame is completely received at the configured baud rate. Gaps and corrupted bytes
// are injected as planned; the ground truth pose of every sample is exposed alongside.
#pragma once

#include <array>
#include <cstdint>

#include "lins/common/time.hpp"
#include "tools/lins-sim/faults.hpp"
#include "tools/lins-sim/imu_model.hpp"
#include "tools/lins-sim/trajectory.hpp"

namespace lins::sim {

inline constexpr std::uint16_t kFirstPacketCounter = 60'000;  ///< wraps after 5536 samples
inline constexpr std::uint32_t kStatusWord =
    0x00000047;  ///< self-test, orientation, GNSS fix, clock synced
inline constexpr TimeNs kDeviceUptimeAtStart =
    1234 * kNsPerSec + 567'800'000;  ///< SampleTimeFine origin

struct ImuFrame {
  std::uint64_t index = 0;
  TimeNs sample_time = 0;
  TimeNs receive_time = 0;
  std::uint16_t counter = 0;
  std::uint32_t sample_time_fine = 0;
  ImuReading reading;
  TrajectoryState truth;
  std::array<std::uint8_t, 128> bytes{};
  std::size_t size = 0;
  bool dropped = false;  ///< inside an IMU gap: not sent
};

class ImuStream {
 public:
  ImuStream(ImuModel& model, const Trajectory& trajectory, double rate_hz, std::uint32_t baud,
            TimeNs start, TimeNs end, const FaultPlan& faults, FaultLog& log, std::uint64_t seed);

  /// Next sample (sent or dropped); false when the run is over.
  bool next(ImuFrame& out);
  [[nodiscard]] std::uint64_t sample_count() const noexcept;
  [[nodiscard]] TimeNs sample_time(std::uint64_t k) const noexcept;
  [[nodiscard]] std::uint64_t file_offset() const noexcept { return mtb_offset_; }

 private:
  void encode(ImuFrame& f) const;

  ImuModel& model_;
  const Trajectory& trajectory_;
  TimeNs period_;
  double byte_time_ns_;
  TimeNs start_;
  TimeNs end_;
  const FaultPlan& faults_;
  FaultLog& log_;
  std::uint64_t seed_;
  std::uint64_t next_ = 0;
  TimeNs last_receive_ = 0;
  std::uint64_t mtb_offset_ = 0;
};

}  // namespace lins::sim
