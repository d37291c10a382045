#include "sensor_frontends.hpp"

#include <cmath>

#include "drivers/velodyne/vlp16_calibration.hpp"
#include "drivers/velodyne/vlp16_position.hpp"
#include "drivers/xsens/xbus_constants.hpp"

namespace lins::app {
namespace {

LidarGeometry initial_geometry(const std::optional<Vlp16Decoder>& vlp16,
                               const std::optional<Rs16Decoder>& rs16) {
  if (vlp16) return vlp16->geometry();
  return rs16->geometry();
}

Vlp16DecoderOptions vlp16_options(const LidarConfig& c) {
  Vlp16DecoderOptions o;
  o.model = c.model;
  o.min_range_m = static_cast<float>(c.min_range);
  o.max_range_m = static_cast<float>(c.max_range);
  return o;
}

constexpr std::uint32_t kUsPerHour = 3'600'000'000U;

LidarStreamIntegrityParams integrity_params(const LidarConfig& c) {
  LidarStreamIntegrityParams p;
  p.max_rate_factor = c.max_packet_rate_factor;
  return p;
}

/// wire-formats.md §1.9: the timestamp is within the hour (the decoder checks it), the PPS byte
/// is 0..3 and the NMEA field is empty or starts with '$'.
bool valid_position_packet(ByteSpan data) {
  const auto p = decode_vlp16_position_packet(data);
  if (!p) return false;
  return p->pps != Vlp16PpsStatus::kInvalid &&
         (p->sentence_length == 0 || p->sentence[0] == '$');
}

}  // namespace

LidarFrontEnd::LidarFrontEnd(const Config& config)
    : config_(config.lidar),
      vlp16_(config.lidar.model == LidarModel::kRs16
                 ? std::nullopt
                 : std::optional<Vlp16Decoder>(std::in_place, vlp16_options(config.lidar))),
      rs16_(config.lidar.model == LidarModel::kRs16
                ? std::optional<Rs16Decoder>(std::in_place, config.lidar)
                : std::nullopt),
      geometry_(initial_geometry(vlp16_, rs16_)),
      clock_(config.lidar),
      assembler_(config.lidar, geometry_),
      integrity_(integrity_params(config.lidar)),
      hold_ns_(from_seconds(config.lidar.integrity_hold_s)) {}

bool LidarFrontEnd::decode(const io::SourceRecord& r) {
  if (vlp16_) {
    const auto res = vlp16_->decode(r.data, *points_);
    if (!res) ++stats_.decode_errors;
    return res.has_value();
  }
  const auto res = rs16_->decode_msop(r.data, *points_);
  if (!res) ++stats_.decode_errors;
  return res.has_value();
}

void LidarFrontEnd::process_aux(const io::SourceRecord& r) {
  const bool valid = vlp16_ ? valid_position_packet(r.data) : rs16_->process_difop(r.data).has_value();
  ++(valid ? stats_.aux_packets : stats_.aux_errors);
}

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
  if (r.dst_port == config_.aux_port && r.dst_port != config_.port) {
    process_aux(r);
    return std::nullopt;
  }
  if (r.dst_port != config_.port && r.dst_port != 0) {
    ++stats_.other_ports;
    return std::nullopt;
  }
  if (!decode(r)) return std::nullopt;
  ++stats_.decoded;
  last_receive_ = r.receive_time;
  // Before the clock: a forged stamp must not move the clock's offset estimate either.
  if (!passes_integrity(r.receive_time)) return std::nullopt;
  drop_impossible_points();
  const LidarTime t = clock_.resolve(points_->stamp, r.receive_time);
  if (!t.valid) ++stats_.invalid_stamps;
  return flag(assembler_.process(*points_, t.time), r.receive_time);
}

ImuFrontEnd::ImuFrontEnd(const Config& config)
    : max_acceleration_(config.imu.max_acceleration),
      max_angular_rate_(config.imu.max_angular_rate),
      clock_(config.imu) {}

bool ImuFrontEnd::physical(const xsens::MtData2Message& m) {
  bool finite = true;
  bool in_range = true;
  for (std::size_t i = 0; i < 3; ++i) {
    finite = finite && std::isfinite(m.acceleration[i]) && std::isfinite(m.rate_of_turn[i]);
    in_range = in_range && std::abs(m.acceleration[i]) <= max_acceleration_ &&
               std::abs(m.rate_of_turn[i]) <= max_angular_rate_;
  }
  if (!finite) {
    ++stats_.rejected_nonfinite;
  } else if (!in_range) {
    ++stats_.rejected_out_of_range;
  }
  return finite && in_range;
}

bool ImuFrontEnd::to_sample(const xsens::XbusFrame& f, std::optional<TimeNs> rx, ImuSample& out) {
  using xsens::MtData2Field;
  if (f.mid != xsens::mid::kMtData2) {
    ++stats_.other_frames;
    return false;
  }
  ++stats_.mtdata2;
  const auto m = xsens::decode_mtdata2(f.payload);
  if (!m) {
    ++stats_.decode_errors;
    return false;
  }
  if (!m->has(MtData2Field::kAcceleration) || !m->has(MtData2Field::kRateOfTurn)) {
    ++stats_.no_inertial_data;
    return false;
  }
  if (!physical(*m)) return false;  // before the clock: a bad frame must not move it either
  ImuTimeFields tf;
  if (m->has(MtData2Field::kUtcTime) && m->utc_fields_in_range) tf.utc_ns = m->utc_time_ns;
  tf.utc_flags = m->utc.flags;
  if (m->has(MtData2Field::kSampleTimeFine)) tf.sample_time_fine = m->sample_time_fine;
  const auto t = clock_.resolve(tf, rx);
  if (!t) {
    ++stats_.untimed;
    return false;
  }
  out.time = t->time;
  out.accel = m->acceleration;
  out.gyro = m->rate_of_turn;
  out.status_word = m->status_word;
  if (m->has(MtData2Field::kPacketCounter)) {
    if (have_counter_ && m->packet_counter < last_counter_) counter_high_ += 0x10000U;
    have_counter_ = true;
    last_counter_ = m->packet_counter;
    out.packet_counter = counter_high_ + m->packet_counter;
  }
  ++stats_.samples;
  return true;
}

}  // namespace lins::app
