// RS-LiDAR-16 MSOP decoding (wire-formats.md §2.2-§2.9): a pure function from 1248 bytes to a
// caller-owned PacketPoints. No I/O, no allocation. DIFOP decoding lives in rs16_difop.hpp.
#pragma once

#include <cstdint>

#include "drivers/robosense/rs16_calibration.hpp"
#include "drivers/robosense/rs16_difop.hpp"
#include "drivers/robosense/rs16_error.hpp"
#include "drivers/robosense/rs16_timing.hpp"
#include "lins/common/bytes.hpp"
#include "lins/common/expected.hpp"
#include "lins/common/lidar_types.hpp"

namespace lins {

struct Rs16DecodeOptions {
  double min_range_m = 0.4;    ///< returns closer than this (and distance 0) are dropped, counted
  double max_range_m = 130.0;  ///< returns farther than this are dropped, counted
  Rs16Timing timing = Rs16Timing::kStandard;
  /// Block-to-block azimuth steps above this (a restricted FOV) use the nominal step (§2.7).
  std::uint16_t fov_gap_cdeg = 100;
};

struct Rs16MsopResult {
  float temperature_c = 0.F;
  Rs16CalibrationSource calibration_source = Rs16CalibrationSource::kNominal;
  bool calibration_from_difop = false;  ///< the angles came from a DIFOP table
  bool difop_seen = false;  ///< return mode / rpm came from DIFOP (else single strongest assumed)
  bool tail_ok = false;     ///< 00 FF at 1246 (informational)
};

/// Decodes one MSOP payload into `out` (overwritten; out.count valid entries). Errors: wrong
/// size, wrong magic (Helios-16P reported separately), corrupt timestamp, no valid block. Bad
/// blocks (flag != FF EE or azimuth >= 36000) are counted in out.bad_blocks, the rest decoded.
[[nodiscard]] Expected<Rs16MsopResult, Rs16Error> decode_rs16_msop(
    ByteSpan payload, const Rs16Calibration& calibration, const Rs16DecodeOptions& options,
    PacketPoints& out) noexcept;

/// Sign-magnitude temperature at offsets 38/39 (§2.3): 0.0625 degC per LSB.
[[nodiscard]] constexpr float decode_rs16_temperature(std::uint8_t byte38,
                                                      std::uint8_t byte39) noexcept {
  const auto magnitude = static_cast<unsigned>(((byte39 & 0x7FU) << 5U) | (byte38 >> 3U));
  const float celsius = static_cast<float>(magnitude) * 0.0625F;
  return (byte39 & 0x80U) != 0 ? -celsius : celsius;
}

static_assert(decode_rs16_temperature(0x80, 0x01) == 3.0F);
static_assert(decode_rs16_temperature(0x00, 0x81) == -2.0F);

}  // namespace lins
