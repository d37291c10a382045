#include "lins/frontend/lidar_driver.hpp"

#include "drivers/velodyne/vlp16_position.hpp"

namespace lins {
namespace {

class Vlp16Driver final : public LidarDriver {
 public:
  explicit Vlp16Driver(const LidarConfig& config)
      : LidarDriver(config.model), decoder_(vlp16_decoder_options(config)) {}

  bool decode(ByteSpan payload, PacketPoints& out) noexcept override {
    const auto info = decoder_.decode(payload, out);
    if (info) product_id_ = info->product_id;
    return info.has_value();
  }
  /// wire-formats.md §1.9: the timestamp is within the hour (the decoder checks it), the PPS
  /// byte is 0..3 and the NMEA field is empty or starts with '$'.
  bool process_aux(ByteSpan payload) noexcept override {
    const auto p = decode_vlp16_position_packet(payload);
    return p && p->pps != Vlp16PpsStatus::kInvalid &&
           (p->sentence_length == 0 || p->sentence[0] == '$');
  }
  [[nodiscard]] LidarGeometry geometry() const noexcept override { return decoder_.geometry(); }
  [[nodiscard]] std::optional<std::uint8_t> product_id() const noexcept override {
    return product_id_;
  }

 private:
  Vlp16Decoder decoder_;
  std::optional<std::uint8_t> product_id_;
};

class Rs16Driver final : public LidarDriver {
 public:
  explicit Rs16Driver(const LidarConfig& config)
      : LidarDriver(config.model), decoder_(rs16_decoder_options(config)) {}

  bool decode(ByteSpan payload, PacketPoints& out) noexcept override {
    return decoder_.decode_msop(payload, out).has_value();
  }
  bool process_aux(ByteSpan payload) noexcept override {
    return decoder_.process_difop(payload).has_value();
  }
  [[nodiscard]] LidarGeometry geometry() const noexcept override { return decoder_.geometry(); }
  [[nodiscard]] std::optional<std::uint8_t> product_id() const noexcept override {
    return std::nullopt;
  }

 private:
  Rs16Decoder decoder_;
};

}  // namespace

LidarPort classify_lidar_port(const LidarConfig& config, std::uint16_t dst_port) noexcept {
  if (dst_port == config.aux_port && dst_port != config.port) return LidarPort::kAux;
  if (dst_port == config.port || dst_port == 0) return LidarPort::kData;
  return LidarPort::kOther;
}

LidarDatagram decode_lidar_datagram(LidarDriver& driver, const LidarConfig& config,
                                    const io::SourceRecord& record, PacketPoints& out) noexcept {
  switch (classify_lidar_port(config, record.dst_port)) {
    case LidarPort::kAux:
      return driver.process_aux(record.data) ? LidarDatagram::kAux : LidarDatagram::kBadAux;
    case LidarPort::kOther:
      return LidarDatagram::kOtherPort;
    case LidarPort::kData:
      break;
  }
  return driver.decode(record.data, out) ? LidarDatagram::kData : LidarDatagram::kBadData;
}

Vlp16DecoderOptions vlp16_decoder_options(const LidarConfig& config) noexcept {
  Vlp16DecoderOptions o;
  o.model = config.model;
  o.min_range_m = static_cast<float>(config.min_range);
  o.max_range_m = static_cast<float>(config.max_range);
  return o;
}

Rs16DecoderOptions rs16_decoder_options(const LidarConfig& config) {
  Rs16DecoderOptions o;
  o.decode.min_range_m = config.min_range;
  o.decode.max_range_m = config.max_range;
  o.vertical_angles_deg = config.vertical_angles_deg;
  o.distance_resolution_m = config.rs16_distance_resolution;
  return o;
}

std::unique_ptr<LidarDriver> make_lidar_driver(const LidarConfig& config) {
  if (config.model == LidarModel::kRs16) return std::make_unique<Rs16Driver>(config);
  return std::make_unique<Vlp16Driver>(config);
}

}  // namespace lins
