#include "sensor_watch.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>

namespace lins::app {
namespace {

std::uint32_t silent_ms(TimeNs last, TimeNs now) {
  if (last == 0) return pipeline::kSilentNever;
  return static_cast<std::uint32_t>(
      std::clamp<TimeNs>((now - last) / kNsPerMs, 0, pipeline::kSilentNever - 1));
}

TimeNs realtime_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

void SensorWatch::on_pose(TimeNs now) noexcept {
  last_pose_ = now;
}

void SensorWatch::watch(const char* sensor, Silence& s, TimeNs last, TimeNs now) {
  const TimeNs reference = last != 0 ? last : start_;
  if (!s.lost && now - reference > kSilentNs) {
    s.lost = true;
    s.since = reference;
    if (last == 0) {
      spdlog::warn("{}: no data since the start ({:.1f} s)", sensor, to_seconds(now - start_));
    } else {
      spdlog::warn("{}: data lost: nothing for {:.1f} s", sensor, to_seconds(now - last));
    }
  } else if (s.lost && last != 0 && last > s.since && now - last <= kSilentNs) {
    s.lost = false;
    spdlog::info("{}: data again after {:.2f} s without", sensor, to_seconds(last - s.since));
  }
}

std::optional<pipeline::StatusMessage> SensorWatch::poll(TimeNs now, TimeNs last_lidar) {
  watch("imu", imu_, last_pose_, now);
  watch("lidar", lidar_, last_lidar, now);
  const TimeNs quiet_since = last_pose_ != 0 ? last_pose_ : start_;
  if (now - quiet_since < kStatusPeriodNs || now - last_status_ < kStatusPeriodNs) {
    return std::nullopt;
  }
  // A fixed 100 ms cadence (not 100 ms after the last loop wake-up): 10 Hz on average however
  // late the output loop polls.
  last_status_ =
      last_status_ == 0 ? now : std::max(last_status_ + kStatusPeriodNs, now - kStatusPeriodNs);
  pipeline::StatusMessage m;
  m.state = last_pose_ == 0 ? pipeline::StreamState::kNoImuYet : pipeline::StreamState::kImuLost;
  m.time = realtime_ns();
  m.imu_silent_ms = silent_ms(last_pose_, now);
  m.lidar_silent_ms = silent_ms(last_lidar, now);
  m.imu_reconnects = static_cast<std::uint8_t>(std::min<std::uint64_t>(imu_reconnects_, 255));
  m.sensors = static_cast<std::uint8_t>(
      (m.imu_silent_ms < kSilentNs / kNsPerMs ? pipeline::kStatusSensorImu : 0) |
      (m.lidar_silent_ms < kSilentNs / kNsPerMs ? pipeline::kStatusSensorLidar : 0));
  return m;
}

}  // namespace lins::app
