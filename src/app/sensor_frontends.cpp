#include "sensor_frontends.hpp"

#include "drivers/velodyne/vlp16_calibration.hpp"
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
      assembler_(config.lidar, geometry_) {}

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

std::optional<Scan> LidarFrontEnd::process(const io::SourceRecord& r) {
  ++stats_.datagrams;
  if (r.dst_port == config_.aux_port && r.dst_port != config_.port) {
    ++stats_.aux_packets;
    if (rs16_) (void)rs16_->process_difop(r.data);
    return std::nullopt;
  }
  if (r.dst_port != config_.port && r.dst_port != 0) {
    ++stats_.other_ports;
    return std::nullopt;
  }
  if (!decode(r)) return std::nullopt;
  ++stats_.decoded;
  const LidarTime t = clock_.resolve(points_->stamp, r.receive_time);
  if (!t.valid) ++stats_.invalid_stamps;
  return assembler_.process(*points_, t.time);
}

ImuFrontEnd::ImuFrontEnd(const Config& config) : clock_(config.imu) {}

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
