#include "lidar_packets.hpp"

#include "drivers/velodyne/vlp16_position.hpp"

namespace lins::tools {

LidarPacketDecoder::LidarPacketDecoder(const LidarConfig& config) : config_(config) {
  if (config_.model == LidarModel::kRs16) {
    rs16_.emplace(config_);
  } else {
    Vlp16DecoderOptions o;
    o.model = config_.model;
    o.min_range_m = static_cast<float>(config_.min_range);
    o.max_range_m = static_cast<float>(config_.max_range);
    vlp16_.emplace(o);
  }
}

LidarGeometry LidarPacketDecoder::geometry() const noexcept {
  return rs16_ ? rs16_->geometry() : vlp16_->geometry();
}

LidarPacketDecoder::Kind LidarPacketDecoder::decode(const io::SourceRecord& rec,
                                                    PacketPoints& out) {
  if (rec.dst_port != config_.port && rec.dst_port != config_.aux_port && rec.dst_port != 0) {
    ++counts_.other_ports[rec.dst_port];
    return Kind::kOtherPort;
  }
  return rs16_ ? decode_robosense(rec, out) : decode_velodyne(rec, out);
}

void LidarPacketDecoder::count_points(const PacketPoints& out) {
  ++counts_.data_packets;
  counts_.points += out.count;
  counts_.bad_blocks += out.bad_blocks;
  counts_.filtered_points += out.filtered_points;
  counts_.return_mode = out.return_mode;
}

LidarPacketDecoder::Kind LidarPacketDecoder::decode_velodyne(const io::SourceRecord& rec,
                                                             PacketPoints& out) {
  if (rec.dst_port == config_.aux_port && rec.dst_port != config_.port) {
    const auto pos = decode_vlp16_position_packet(rec.data);
    if (!pos) {
      ++counts_.decode_errors;
      return Kind::kRejected;
    }
    ++counts_.aux_packets;
    return Kind::kAux;
  }
  const auto info = vlp16_->decode(rec.data, out);
  if (!info) {
    ++counts_.decode_errors;
    return Kind::kRejected;
  }
  counts_.product_id = info->product_id;
  count_points(out);
  return Kind::kData;
}

LidarPacketDecoder::Kind LidarPacketDecoder::decode_robosense(const io::SourceRecord& rec,
                                                              PacketPoints& out) {
  if (rec.dst_port == config_.aux_port && rec.dst_port != config_.port) {
    if (!rs16_->process_difop(rec.data)) {
      ++counts_.decode_errors;
      return Kind::kRejected;
    }
    ++counts_.aux_packets;
    return Kind::kAux;
  }
  if (!rs16_->decode_msop(rec.data, out)) {
    ++counts_.decode_errors;
    return Kind::kRejected;
  }
  count_points(out);
  return Kind::kData;
}

}  // namespace lins::tools
