#include "lidar_packets.hpp"

namespace lins::tools {

LidarPacketDecoder::LidarPacketDecoder(const LidarConfig& config)
    : config_(config), driver_(make_lidar_driver(config)) {}

LidarPacketDecoder::Kind LidarPacketDecoder::decode(const io::SourceRecord& rec,
                                                    PacketPoints& out) {
  switch (decode_lidar_datagram(*driver_, config_, rec, out)) {
    case LidarDatagram::kOtherPort:
      ++counts_.other_ports[rec.dst_port];
      return Kind::kOtherPort;
    case LidarDatagram::kBadAux:
    case LidarDatagram::kBadData:
      ++counts_.decode_errors;
      return Kind::kRejected;
    case LidarDatagram::kAux:
      ++counts_.aux_packets;
      return Kind::kAux;
    case LidarDatagram::kData:
      break;
  }
  if (const auto id = driver_->product_id()) counts_.product_id = id;
  ++counts_.data_packets;
  counts_.points += out.count;
  counts_.bad_blocks += out.bad_blocks;
  counts_.filtered_points += out.filtered_points;
  counts_.return_mode = out.return_mode;
  return Kind::kData;
}

}  // namespace lins::tools
