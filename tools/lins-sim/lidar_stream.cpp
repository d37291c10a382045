#include "tools/lins-sim/lidar_stream.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lins/common/angles.hpp"

namespace lins::sim {

LidarStream::LidarStream(LidarScanner& scanner, const Trajectory& trajectory, TimeNs start,
                         TimeNs end, const FaultPlan& faults, FaultLog& log, std::uint64_t seed,
                         LidarStreamOptions options)
    : scanner_(scanner),
      trajectory_(trajectory),
      start_(start),
      end_(end),
      faults_(faults),
      log_(log),
      seed_(seed),
      options_(options) {
  next_aux_second_ = (start + kNsPerSec - 1) / kNsPerSec;
}

TimeNs LidarStream::packet_time(std::uint64_t k) const noexcept {
  const auto period = static_cast<TimeNs>(scanner_.spec().packet_period_ns());
  return start_ + (static_cast<TimeNs>(k) * period) / kNsPerUs * kNsPerUs;
}

std::uint64_t LidarStream::packet_count() const noexcept {
  const auto period = static_cast<TimeNs>(scanner_.spec().packet_period_ns());
  return static_cast<std::uint64_t>((end_ - start_) / period);
}

TimeNs LidarStream::data_receive_time(std::uint64_t k) const noexcept {
  // Sent after the packet's last firing; 60..100 us of network and stack latency.
  SimRng rng(mix_seed(seed_, k), RngStream::kTiming);
  return packet_time(k) + scanner_.spec().packet_period_ns() + 60'000 +
         static_cast<TimeNs>(rng.uniform() * 40'000.0);
}

TimeNs LidarStream::aux_send_time(std::int64_t second) const noexcept {
  return second * kNsPerSec + 500 * kNsPerUs;
}

bool LidarStream::next(Datagram& out) {
  while (true) {
    const bool data_left = next_data_ < packet_count();
    const TimeNs aux_t = aux_send_time(next_aux_second_) + 100 * kNsPerUs;
    const bool aux_left = aux_t < end_;
    if (!data_left && !aux_left) return false;
    if (aux_left && (!data_left || aux_t < data_receive_time(next_data_))) {
      const bool dark = faults_.in_lidar_blackout(to_seconds(aux_t - start_));
      if (dark) {
        ++log_.blackout_aux_packets;
        ++next_aux_second_;
        continue;
      }
      emit_aux(out);
      ++next_aux_second_;
      return true;
    }
    if (emit_data(out)) return true;
  }
}

bool LidarStream::emit_data(Datagram& out) {
  const std::uint64_t k = next_data_++;
  const TimeNs t = packet_time(k);
  build_data_packet(scanner_, k, t, packet_, options_.clock_offset);
  if (faults_.in_lidar_blackout(to_seconds(t - start_))) {
    log_.blackout_packets.push_back({k, t, 0});
    return false;
  }
  if (faults_.lose_packet(k)) {
    log_.lost_packets.push_back({k, t, 0});
    return false;
  }
  const LidarSensorSpec& spec = scanner_.spec();
  out.receive_time = data_receive_time(k) + options_.clock_offset;
  out.src_ip = spec.sensor_ip;
  out.dst_ip = spec.host_ip;
  out.src_port = spec.data_port;
  out.dst_port = spec.data_port;
  out.size = packet_.size;
  std::copy_n(packet_.bytes.begin(), packet_.size, out.bytes.begin());
  out.is_data = true;
  out.data_index = k;
  CorruptedByte c;
  if (faults_.corrupt_lidar(k, out.bytes.data(), out.size, c)) {
    c.time = t;
    log_.lidar_corruptions.push_back(c);
  }
  for (std::size_t s = 0; s < packet_.sequence_count; ++s) {
    for (std::size_t i = 0; i < 16; ++i) {
      stats_.returns += packet_.sequences[s].last[i].range > 0.0 ? 1 : 0;
    }
  }
  ++stats_.data_packets_sent;
  return true;
}

void LidarStream::emit_aux(Datagram& out) {
  const LidarSensorSpec& spec = scanner_.spec();
  const TimeNs send = aux_send_time(next_aux_second_);
  const TimeNs stamp = send + options_.clock_offset;
  out.receive_time = stamp + 100 * kNsPerUs;
  out.src_ip = spec.sensor_ip;
  out.dst_ip = spec.host_ip;
  out.src_port = spec.aux_port;
  out.dst_port = spec.aux_port;
  out.is_data = false;
  if (spec.model == LidarModel::kRs16) {
    const auto bytes = build_difop_packet(spec, stamp);
    std::copy(bytes.begin(), bytes.end(), out.bytes.begin());
    out.size = bytes.size();
  } else {
    const TrajectoryState s = trajectory_.at(to_seconds(send - start_));
    constexpr double kMetresPerDeg = 111'320.0;
    const GeoOrigin& geo = options_.geo;
    const double lat = geo.lat_deg + s.p.y() / kMetresPerDeg;
    const double lon = geo.lon_deg + s.p.x() / (kMetresPerDeg * std::cos(geo.lat_deg * kDegToRad));
    double course = 90.0 - std::atan2(s.v.y(), s.v.x()) * kRadToDeg;
    course = std::fmod(course + 360.0, 360.0);
    const auto bytes =
        build_position_packet(stamp, next_aux_second_, lat, lon, s.v.head<2>().norm(), course);
    std::copy(bytes.begin(), bytes.end(), out.bytes.begin());
    out.size = bytes.size();
  }
  ++stats_.aux_packets_sent;
}

}  // namespace lins::sim
