#include "lins/frontend/lidar_front_end.hpp"

#include <algorithm>
#include <cmath>

namespace lins {
namespace {

constexpr std::uint32_t kUsPerHour = 3'600'000'000U;

LidarStreamIntegrityParams integrity_params(const LidarConfig& c) {
  LidarStreamIntegrityParams p;
  p.max_rate_factor = c.max_packet_rate_factor;
  return p;
}

}  // namespace

LidarFrontEnd::LidarFrontEnd(const Config& config)
    : config_(config.lidar),
      driver_(make_lidar_driver(config.lidar)),
      geometry_(driver_->geometry()),
      clock_(config.lidar),
      assembler_(config.lidar, geometry_),
      integrity_(integrity_params(config.lidar)),
      hold_ns_(from_seconds(config.lidar.integrity_hold_s)) {}

bool LidarFrontEnd::passes_integrity(TimeNs receive_time) {
  const LidarStamp& st = points_->stamp;
  if (st.kind == LidarStamp::Kind::kMicrosPastHour && st.us_past_hour >= kUsPerHour) {
    return true;  // out of range: the clock counts it (lidar.invalid_stamps) and uses receive time
  }
  const PacketSummary summary{points_->stamp, points_->first_azimuth_cdeg, points_->duration_ns,
                              receive_time};
  if (integrity_.check(summary) == IntegrityVerdict::kAccepted) return true;
  rejected_since_scan_ = true;
  have_rejection_ = true;
  last_rejection_ = receive_time;
  return false;
}

void LidarFrontEnd::drop_impossible_points() {
  const auto max_range = static_cast<float>(config_.max_range);
  std::size_t kept = 0;
  const std::size_t n = std::min<std::size_t>(points_->count, PacketPoints::kCapacity);
  for (std::size_t i = 0; i < n; ++i) {
    const LidarPoint& p = points_->points[i];
    const bool ok = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) &&
                    std::isfinite(p.range) && p.range <= max_range;
    if (!ok) {
      ++stats_.rejected_points;
      continue;
    }
    if (kept != i) points_->points[kept] = p;
    ++kept;
  }
  points_->count = static_cast<std::uint16_t>(kept);
}

std::optional<Scan> LidarFrontEnd::flag(std::optional<Scan> scan, TimeNs now) {
  if (!scan) return scan;
  scan->suspect = rejected_since_scan_ || (have_rejection_ && now - last_rejection_ <= hold_ns_);
  rejected_since_scan_ = false;
  if (scan->suspect) ++stats_.flagged_scans;
  return scan;
}

std::optional<Scan> LidarFrontEnd::process(const io::SourceRecord& r) {
  ++stats_.datagrams;
  switch (decode_lidar_datagram(*driver_, config_, r, *points_)) {
    case LidarDatagram::kAux:
      ++stats_.aux_packets;
      return std::nullopt;
    case LidarDatagram::kBadAux:
      ++stats_.aux_errors;
      return std::nullopt;
    case LidarDatagram::kOtherPort:
      ++stats_.other_ports;
      return std::nullopt;
    case LidarDatagram::kBadData:
      ++stats_.decode_errors;
      return std::nullopt;
    case LidarDatagram::kData:
      break;
  }
  ++stats_.decoded;
  last_receive_ = r.receive_time;
  // Before the clock: a forged stamp must not move the clock's offset estimate either.
  if (!passes_integrity(r.receive_time)) return std::nullopt;
  drop_impossible_points();
  const LidarTime t = clock_.resolve(points_->stamp, r.receive_time);
  if (!t.valid) ++stats_.invalid_stamps;
  return flag(assembler_.process(*points_, t.time), r.receive_time);
}

}  // namespace lins
