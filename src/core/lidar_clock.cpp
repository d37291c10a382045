#include "lins/core/lidar_clock.hpp"

#include <cstdlib>

namespace lins {
namespace {
constexpr std::uint32_t kUsPerHour = 3'600'000'000U;

TimeNs floor_div(TimeNs a, TimeNs b) noexcept {
  TimeNs q = a / b;
  if ((a % b != 0) && ((a < 0) != (b < 0))) {
    --q;
  }
  return q;
}
}  // namespace

LidarClock::LidarClock(TimeNs max_offset_ns, const ClockOffsetConfig& offset)
    : max_offset_ns_(max_offset_ns), offset_(offset) {}

LidarClock::LidarClock(const LidarConfig& config)
    : LidarClock(from_seconds(config.max_clock_offset_s)) {}

TimeNs LidarClock::resolve_hour(std::uint32_t us_past_hour, TimeNs reference) noexcept {
  const TimeNs hour_start = floor_div(reference, kNsPerHour) * kNsPerHour;
  TimeNs t = hour_start + static_cast<TimeNs>(us_past_hour) * kNsPerUs;
  if (t - reference > kHalfHour) {
    t -= kNsPerHour;  // sensor just before the hour, reference just after
  } else if (reference - t > kHalfHour) {
    t += kNsPerHour;  // sensor just after the hour, reference just before
  }
  return t;
}

TimeNs LidarClock::sensor_time(const LidarStamp& stamp, TimeNs reference, bool& valid) {
  valid = true;
  if (stamp.kind == LidarStamp::Kind::kUtcNs) {
    return stamp.utc_ns;
  }
  if (stamp.us_past_hour >= kUsPerHour) {
    valid = false;
    ++stats_.invalid_stamps;
    return reference;
  }
  if (have_last_ &&
      stamp.us_past_hour<last_us_&& static_cast<TimeNs>(last_us_ - stamp.us_past_hour) * kNsPerUs>
          kHalfHour) {
    ++stats_.rollovers;  // e.g. 3599.99 s -> 0.01 s; a small decrease is only reordering
  }
  have_last_ = true;
  last_us_ = stamp.us_past_hour;
  // The hour: from the newest resolved sensor time once there is one (the sensor clock runs
  // on), so a receive clock step of hours moves no packet by an hour and the offset estimator
  // sees a continuous device clock, which makes the step a re-anchored receive step.
  const TimeNs t = resolve_hour(stamp.us_past_hour, have_sensor_ ? last_sensor_ : reference);
  const TimeNs naive = floor_div(reference, kNsPerHour) * kNsPerHour +
                       static_cast<TimeNs>(stamp.us_past_hour) * kNsPerUs;
  if (std::llabs(t - naive) == kNsPerHour) {
    ++stats_.hour_corrections;  // the receive clock's hour was +-1 h off the sensor's
  }
  return t;
}

LidarTime LidarClock::resolve(const LidarStamp& stamp, TimeNs receive_time) {
  ++stats_.packets;
  LidarTime out;
  // The receive clock with its steps taken out (the run clock); equal to receive_time until the
  // host clock steps.
  const TimeNs receive = receive_time + offset_.receive_correction();
  // Unlocked, the hour is resolved against the expected sensor time (receive - offset), so a
  // sensor that free-runs ~30 min away from the host never flips between hours.
  const TimeNs reference = receive - (locked_ ? 0 : stats_.offset_ns);
  TimeNs sensor = sensor_time(stamp, reference, out.valid);
  if (!out.valid) {
    // An impossible stamp carries no time: the receive clock's, unless that is far from the
    // newest packet (a receive step not yet absorbed), then the newest packet's time, so one
    // bad stamp never opens a gap of hours.
    const bool receive_near = latest_ == 0 || std::llabs(receive - latest_) <= kMaxInvalidGapNs;
    out.time = receive_near ? receive : latest_;
    out.locked = locked_;
    return out;
  }
  switch (offset_.add(sensor, receive_time)) {
    case ClockOffsetEstimator::Result::kReset:
      ++stats_.clock_steps;  // GPS lock gained/lost: start over from the receive clock
      if (stamp.kind == LidarStamp::Kind::kMicrosPastHour) {
        sensor = resolve_hour(stamp.us_past_hour, receive);  // the sensor jumped: receive's hour
        offset_.reset();
        offset_.add(sensor, receive_time);
      }
      break;
    case ClockOffsetEstimator::Result::kReceiveStep:
      ++stats_.receive_steps;  // the host clock stepped under a sensor that ran on: absorbed
      break;
    default:
      break;
  }
  have_sensor_ = true;
  last_sensor_ = sensor;
  stats_.receive_correction_ns = offset_.receive_correction();
  stats_.offset_ns = offset_.offset_at(sensor);
  const bool now_locked = std::llabs(stats_.offset_ns) <= max_offset_ns_;
  if (now_locked != locked_ && stats_.packets > 1) {
    ++stats_.lock_changes;
  }
  locked_ = now_locked;
  out.locked = locked_;
  if (locked_) {
    out.time = sensor;
  } else {
    ++stats_.unlocked_packets;
    out.time = sensor + stats_.offset_ns;
  }
  if (stats_.packets > 1 && out.time < latest_) {
    ++stats_.reordered;
  } else {
    latest_ = out.time;
  }
  return out;
}

}  // namespace lins
