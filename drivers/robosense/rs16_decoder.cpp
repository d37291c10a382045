#include "drivers/robosense/rs16_decoder.hpp"

#include <cstddef>

namespace lins {

Rs16Decoder::Rs16Decoder(const Rs16DecoderOptions& options)
    : calibration_(Rs16Calibration::from_options(options.vertical_angles_deg,
                                                 options.distance_resolution_m)),
      options_(options.decode) {}

void Rs16Decoder::count_error(Rs16Error e) noexcept {
  switch (e) {
    case Rs16Error::kWrongSize:
      ++stats_.wrong_size;
      break;
    case Rs16Error::kWrongMagic:
      ++stats_.wrong_magic;
      break;
    case Rs16Error::kHelios16pPacket:
      ++stats_.helios_packets;
      break;
    case Rs16Error::kCorruptTimestamp:
      ++stats_.corrupt_timestamps;
      break;
    case Rs16Error::kNoValidBlocks:
      ++stats_.no_valid_blocks;
      break;
  }
}

Expected<Rs16MsopResult, Rs16Error> Rs16Decoder::decode_msop(ByteSpan payload,
                                                             PacketPoints& out) noexcept {
  ++stats_.msop_packets;
  auto result = decode_rs16_msop(payload, calibration_, options_, out);
  if (!result) {
    count_error(result.error());
    if (result.error() == Rs16Error::kNoValidBlocks) {
      stats_.bad_blocks += out.bad_blocks;
    }
    return result;
  }
  ++stats_.msop_decoded;
  stats_.msop_before_difop += result->difop_seen ? 0 : 1;
  stats_.bad_blocks += out.bad_blocks;
  stats_.filtered_points += out.filtered_points;
  return result;
}

Expected<Rs16DifopApplied, Rs16Error> Rs16Decoder::process_difop(ByteSpan payload) noexcept {
  ++stats_.difop_packets;
  const auto info = decode_rs16_difop(payload);
  if (!info) {
    count_error(info.error());
    return Unexpected{info.error()};
  }
  ++stats_.difop_decoded;
  stats_.difop_corrupt_utc += info->utc_valid ? 0 : 1;
  bool changed = false;
  for (std::size_t ch = 0; ch < rs16::kChannels; ++ch) {
    changed = changed || info->vertical_angles_deg[ch] != calibration_.vertical_angle_deg(ch);
  }
  const Rs16DifopApplied applied = calibration_.apply_difop(info.value());
  stats_.difop_angle_tables_rejected += applied.angles ? 0 : 1;
  stats_.calibration_changes += changed && applied.angles ? 1 : 0;
  device_info_ = info.value();
  return applied;
}

}  // namespace lins
