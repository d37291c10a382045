#include "lins/core/imu_clock.hpp"

#include <algorithm>

namespace lins {
namespace {
ClockOffsetConfig offset_config(const ImuConfig& c) {
  ClockOffsetConfig o;
  o.segment_ns = from_seconds(c.clock_segment_s);
  o.segments = c.clock_segments;
  o.jump_ns = from_seconds(c.clock_jump_s);
  return o;
}
}  // namespace

ImuClock::ImuClock(const ClockOffsetConfig& offset, double rate_hz)
    : offset_(offset), period_ns_(from_seconds(1.0 / std::max(rate_hz, 1.0))) {}

ImuClock::ImuClock(const ImuConfig& config) : ImuClock(offset_config(config), config.rate_hz) {}

void ImuClock::set_replay_anchor(TimeNs anchor) noexcept {
  anchor_ = anchor;
  anchor_device_.reset();
}

TimeNs ImuClock::unwrap(std::uint32_t stf, bool& reset) {
  reset = false;
  if (!have_stf_) {
    have_stf_ = true;
    last_stf_ = stf;
    ticks_ = stf;
    return ticks_ * kSampleTimeFineTickNs;
  }
  const std::uint32_t forward = stf - last_stf_;  // modulo 2^32
  if (forward < 0x8000'0000U) {
    if (stf < last_stf_) {
      ++stats_.wraps;
    }
    ticks_ += forward;
    last_stf_ = stf;
    return ticks_ * kSampleTimeFineTickNs;
  }
  const std::int64_t back = (std::int64_t{1} << 32) - forward;
  if (back * kSampleTimeFineTickNs <= kReorderTolerance) {
    ++stats_.reordered;
    return (ticks_ - back) * kSampleTimeFineTickNs;
  }
  reset = true;  // the counter restarted (power cycle, daily reset): a new device timeline
  last_stf_ = stf;
  ticks_ = stf;
  return ticks_ * kSampleTimeFineTickNs;
}

void ImuClock::count_source(ImuTimeSource s) {
  if (have_source_ && s != last_source_) {
    ++stats_.source_changes;
  }
  have_source_ = true;
  last_source_ = s;
}

std::optional<ImuTime> ImuClock::from_sample_time(TimeNs device, bool reset,
                                                  std::optional<TimeNs> receive_time) {
  ImuTime out;
  out.reset = reset;
  if (receive_time) {
    if (reset) {
      offset_.reset();
    }
    const auto result = offset_.add(device, *receive_time);
    if (result == ClockOffsetEstimator::Result::kReset) {
      out.reset = true;
    } else if (result == ClockOffsetEstimator::Result::kReceiveStep) {
      ++stats_.receive_steps;  // the host clock stepped, SampleTimeFine ran on: absorbed
    }
    stats_.receive_correction_ns = offset_.receive_correction();
    stats_.offset_ns = offset_.offset_at(device);
    stats_.drift = offset_.drift();
    out.time = device + stats_.offset_ns;
    out.source = ImuTimeSource::kSampleTimeFine;
    ++stats_.mapped_samples;
    return out;
  }
  if (!anchor_) {
    return std::nullopt;
  }
  if (!anchor_device_) {
    anchor_device_ = device;
  } else if (reset) {
    // Continue one nominal period after the last sample rather than restarting at the anchor.
    anchor_ = last_time_ + period_ns_;
    anchor_device_ = device;
  }
  out.time = *anchor_ + (device - *anchor_device_);
  out.source = ImuTimeSource::kAnchored;
  ++stats_.anchored_samples;
  return out;
}

std::optional<ImuTime> ImuClock::resolve(const ImuTimeFields& fields,
                                         std::optional<TimeNs> receive_time) {
  ++stats_.samples;
  std::optional<ImuTime> out;
  bool reset = false;
  std::optional<TimeNs> device;
  if (fields.sample_time_fine) {
    device = unwrap(*fields.sample_time_fine, reset);
  }
  if (fields.utc_ns && (fields.utc_flags & kUtcValidFlag) != 0) {
    if (device && receive_time) {
      offset_.add(*device, *receive_time);  // keep the fallback mapping warm
    }
    out = ImuTime{*fields.utc_ns, ImuTimeSource::kUtc, reset};
    ++stats_.utc_samples;
  } else if (device) {
    out = from_sample_time(*device, reset, receive_time);
  } else if (receive_time) {
    // On the run clock: with the receive clock's steps seen so far taken out.
    out = ImuTime{*receive_time + offset_.receive_correction(), ImuTimeSource::kReceive, false};
    ++stats_.receive_samples;
  }
  if (!out) {
    ++stats_.untimed_samples;
    return out;
  }
  if (out->reset) {
    ++stats_.resets;
  }
  count_source(out->source);
  last_time_ = out->time;
  return out;
}

}  // namespace lins
