#include "lins/core/lidar_stream_integrity.hpp"

#include <algorithm>
#include <cmath>

namespace lins {
namespace {

constexpr double kFullTurnCdeg = 36000.0;
constexpr double kBucketPackets = 8.0;  ///< burst of in-grid packets tolerated at once
constexpr double kMinRateBound = 1e-6;  ///< cdeg/ns (0.3 % of 600 rpm): spin-up from rest
constexpr double kLatencyDrift = 1e-3;  ///< s/s: sensor clock drift against the receive clock

/// Angle difference wrapped to [-180, 180) deg, in centidegrees.
double wrap_cdeg(double d) noexcept {
  d = std::fmod(d + kFullTurnCdeg / 2.0, kFullTurnCdeg);
  if (d < 0.0) d += kFullTurnCdeg;
  return d - kFullTurnCdeg / 2.0;
}

TimeNs floor_mod(TimeNs a, TimeNs b) noexcept {
  const TimeNs m = a % b;
  return m < 0 ? m + b : m;
}

}  // namespace

LidarStreamIntegrity::LidarStreamIntegrity(const LidarStreamIntegrityParams& params)
    : params_(params) {}

TimeNs LidarStreamIntegrity::sensor_ns(const LidarStamp& s, const Anchor& ref) const noexcept {
  if (s.kind == LidarStamp::Kind::kUtcNs) return s.utc_ns;
  const TimeNs t = static_cast<TimeNs>(s.us_past_hour) * kNsPerUs;
  if (!ref.valid) return t;
  // Microseconds past the hour, unwrapped onto the reference: the nearest hour wins.
  TimeNs d = t - floor_mod(ref.sensor, kNsPerHour);
  if (d >= kNsPerHour / 2) d -= kNsPerHour;
  if (d < -kNsPerHour / 2) d += kNsPerHour;
  return ref.sensor + d;
}

IntegrityVerdict LidarStreamIntegrity::continues(const Anchor& a, TimeNs t, double azimuth,
                                                 const PacketSummary& p,
                                                 bool check_azimuth) const noexcept {
  const TimeNs dt = t - a.sensor;
  const double period = period_ns_ > 0.0 ? period_ns_ : std::max<double>(p.duration_ns, 1.0);
  const double k = std::round(static_cast<double>(dt) / period);
  if (k < -kReorderPackets) return IntegrityVerdict::kRejectedBackwards;
  // A real sensor fires on a fixed grid: whole periods from the anchor.
  if (std::abs(k) <= kGridPackets &&
      std::abs(static_cast<double>(dt) - k * period) > params_.grid_tolerance * period) {
    return IntegrityVerdict::kRejectedInterleaved;
  }
  // A jump ahead must not be stamped later than the receive clock allows: its latency
  // (receive - stamp) is not below the stream's minimum. The next packet itself is not tested,
  // so a step of the receive clock (latency drops once) is taken in.
  if (k >= 2.0 && have_latency_ &&
      static_cast<double>(p.receive_time - t - min_latency_ns_) <
          -params_.receive_slack_periods * period) {
    return IntegrityVerdict::kRejectedInterleaved;
  }
  if (check_azimuth && have_rate_) {
    const double turn = rate_cdeg_per_ns_ * static_cast<double>(dt);
    const double tolerance =
        params_.azimuth_tolerance_cdeg + params_.azimuth_rate_tolerance * std::abs(turn);
    if (std::abs(wrap_cdeg(azimuth - (a.azimuth + turn))) > tolerance) {
      return IntegrityVerdict::kRejectedInterleaved;
    }
  }
  return IntegrityVerdict::kAccepted;
}

bool LidarStreamIntegrity::take_token(TimeNs t, std::uint32_t duration_ns) noexcept {
  // Refilled at max_rate_factor / period per ns of sensor time: the accepted stream may run at
  // most that much faster than the firing timing allows.
  if (t > token_time_) {
    const double refill = params_.max_rate_factor * static_cast<double>(t - token_time_) /
                          std::max<double>(duration_ns, 1.0);
    tokens_ = std::min(kBucketPackets, tokens_ + refill);
    token_time_ = t;
  }
  if (tokens_ < 1.0) return false;
  tokens_ -= 1.0;
  return true;
}

void LidarStreamIntegrity::follow(Anchor& a, TimeNs t, double azimuth, const PacketSummary& p,
                                  bool learn) noexcept {
  const TimeNs dt = t - a.sensor;
  if (dt <= 0) return;  // reordered or repeated: the anchor stays on the newest packet
  const double period = period_ns_ > 0.0 ? period_ns_ : std::max<double>(p.duration_ns, 1.0);
  const auto gap = static_cast<double>(dt);
  if (learn && gap <= 3.0 * period) {
    // A motor's rate changes slowly: one packet moves the estimate by at most 5 % / 16, so the
    // rare forgery inside the tolerances cannot drag it (the real packets pull it back).
    double rate = wrap_cdeg(azimuth - a.azimuth) / gap;
    if (have_rate_) {
      const double bound = 0.05 * std::abs(rate_cdeg_per_ns_) + kMinRateBound;
      rate = std::clamp(rate, rate_cdeg_per_ns_ - bound, rate_cdeg_per_ns_ + bound);
    }
    rate_cdeg_per_ns_ = have_rate_ ? rate_cdeg_per_ns_ + (rate - rate_cdeg_per_ns_) / 16.0 : rate;
    have_rate_ = true;
  }
  if (learn && gap > 0.5 * period && gap < 1.5 * period) {
    period_ns_ = period_ns_ > 0.0 ? period_ns_ + (gap - period_ns_) / 16.0 : gap;
  }
  if (learn && gap < 1.5 * period) {
    // The latency floor, from the packets that simply continue the stream (a jump ahead may
    // be a forgery that got through): follows a drop at once, rises by kLatencyDrift per s.
    const TimeNs latency = p.receive_time - t;
    const auto rise = static_cast<TimeNs>(kLatencyDrift * static_cast<double>(dt));
    min_latency_ns_ = have_latency_ ? std::min(latency, min_latency_ns_ + rise) : latency;
    have_latency_ = true;
  }
  a.sensor = t;
  a.azimuth = azimuth;
  a.receive = p.receive_time;
}

void LidarStreamIntegrity::track_candidate(TimeNs t, double azimuth,
                                           const PacketSummary& p) noexcept {
  if (candidate_.valid && t > candidate_.sensor &&
      continues(candidate_, t, azimuth, p, false) == IntegrityVerdict::kAccepted) {
    follow(candidate_, t, azimuth, p, false);
    ++candidate_run_;
    return;
  }
  // Junk between the candidate's packets does not end it; only its silence does.
  const auto stale_after = static_cast<TimeNs>(kCandidateSilencePackets) *
                           static_cast<TimeNs>(std::max<std::uint32_t>(p.duration_ns, 1U));
  if (candidate_.valid && p.receive_time - candidate_.receive <= stale_after &&
      p.receive_time >= candidate_.receive) {
    return;
  }
  candidate_ = Anchor{true, t, azimuth, p.receive_time};
  candidate_run_ = 1;
  accepted_at_candidate_ = stats_.accepted;
}

IntegrityVerdict LidarStreamIntegrity::reject(IntegrityVerdict v) noexcept {
  switch (v) {
    case IntegrityVerdict::kRejectedRate:
      ++stats_.rejected_rate;
      break;
    case IntegrityVerdict::kRejectedBackwards:
      ++stats_.rejected_backwards;
      break;
    default:
      ++stats_.rejected_interleaved;
      break;
  }
  return v;
}

IntegrityVerdict LidarStreamIntegrity::check(const PacketSummary& p) {
  const TimeNs t = sensor_ns(p.stamp, stream_);
  const auto azimuth = static_cast<double>(p.azimuth_cdeg);
  if (!stream_.valid) {
    stream_ = Anchor{true, t, azimuth, p.receive_time};
    min_latency_ns_ = p.receive_time - t;
    have_latency_ = true;
    tokens_ = kBucketPackets - 1.0;
    token_time_ = t;
    ++stats_.accepted;
    return IntegrityVerdict::kAccepted;
  }
  IntegrityVerdict v = continues(stream_, t, azimuth, p, true);
  if (v != IntegrityVerdict::kAccepted && previous_.valid &&
      continues(previous_, t, azimuth, p, true) == IntegrityVerdict::kAccepted) {
    // It continues the anchor before the last step: that step was a forgery that got through.
    stream_ = previous_;
    ++stats_.rewinds;
    v = IntegrityVerdict::kAccepted;
  }
  if (v == IntegrityVerdict::kAccepted && !take_token(t, p.duration_ns)) {
    v = IntegrityVerdict::kRejectedRate;
  }
  if (v == IntegrityVerdict::kAccepted) {
    if (t > stream_.sensor) previous_ = stream_;
    follow(stream_, t, azimuth, p, true);
    ++stats_.accepted;
    return v;
  }
  track_candidate(t, azimuth, p);
  if (candidate_run_ >= kSwitchPackets && stats_.accepted == accepted_at_candidate_) {
    // The anchored stream fell silent while a coherent one went on: a clock step or a
    // restart of the sensor, not an interleaved second stream. Follow it.
    stream_ = candidate_;
    previous_ = Anchor{};
    have_rate_ = false;  // relearnt on the new stream (the old one may have been a stopped motor)
    min_latency_ns_ = candidate_.receive - candidate_.sensor;
    candidate_ = Anchor{};
    candidate_run_ = 0;
    tokens_ = kBucketPackets - 1.0;
    token_time_ = t;
    ++stats_.switches;
    ++stats_.accepted;
    return IntegrityVerdict::kAccepted;
  }
  return reject(v);
}

}  // namespace lins
