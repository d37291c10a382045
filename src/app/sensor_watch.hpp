// Live daemon: watches the sensors from the output thread. While no pose goes out (a pose is sent
// per IMU sample, so: no IMU data), a status datagram is due every 100 ms (>= 10 Hz), so the
// controller can tell "no data" from "link down"; every loss (silent > 0.5 s) and recovery of
// the IMU and the lidar is logged with its duration. No allocation except in the log lines.
#pragma once

#include <cstdint>
#include <optional>

#include "lins/common/time.hpp"
#include "lins/pipeline/pose_message.hpp"

namespace lins::app {

class SensorWatch {
 public:
  static constexpr TimeNs kStatusPeriodNs = 100 * kNsPerMs;
  static constexpr TimeNs kSilentNs = 500 * kNsPerMs;

  /// `start`: steady clock ns when the sources were opened.
  explicit SensorWatch(TimeNs start) : start_(start) {}

  /// A pose went out at `now` (an IMU sample was processed).
  void on_pose(TimeNs now) noexcept;
  /// The IMU source's reconnect count (io::SourceStats::reconnects), sent in the status message.
  void set_imu_reconnects(std::uint64_t n) noexcept { imu_reconnects_ = n; }
  /// Logs losses and recoveries; returns a status message when one is due (no pose for a
  /// status period). `last_lidar` = steady ns of the newest lidar datagram, 0 = none yet.
  [[nodiscard]] std::optional<pipeline::StatusMessage> poll(TimeNs now, TimeNs last_lidar);

 private:
  struct Silence {
    bool lost = false;
    TimeNs since = 0;  ///< the last data before the silence
  };
  void watch(const char* sensor, Silence& s, TimeNs last, TimeNs now);

  TimeNs start_;
  TimeNs last_pose_ = 0;  ///< 0 = no pose yet
  TimeNs last_status_ = 0;
  TimeNs last_lidar_seen_ = 0;
  std::uint64_t imu_reconnects_ = 0;
  Silence imu_;
  Silence lidar_;
};

}  // namespace lins::app
