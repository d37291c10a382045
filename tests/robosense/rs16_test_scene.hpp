// Test scenes for the RS-16 decoder tests and benchmark: packets of a lidar spinning at a
// constant rate, built through the encoder (there is no real RS-16 capture).
#pragma once

#include <cstdint>

#include "drivers/robosense/rs16_encoder.hpp"
#include "drivers/robosense/rs16_layout.hpp"

namespace lins::test {

/// Block b starts at first_cdeg + step_cdeg * b (mod 36000); record r of block b has distance
/// raw = base_raw + 7 b + 3 r (never 0) and reflectivity (b * 32 + r) mod 256.
inline Rs16MsopSpec rs16_spinning_spec(TimeNs stamp, std::uint16_t first_cdeg,
                                       std::uint16_t step_cdeg, std::uint16_t base_raw = 1000) {
  Rs16MsopSpec spec;
  spec.stamp_utc_ns = stamp;
  spec.temperature_c = 31.5F;
  for (std::size_t b = 0; b < rs16::kBlocks; ++b) {
    spec.azimuth_cdeg[b] = static_cast<std::uint16_t>((first_cdeg + step_cdeg * b) % 36000);
    for (std::size_t r = 0; r < rs16::kRecordsPerBlock; ++r) {
      spec.distance_raw[b][r] = static_cast<std::uint16_t>(base_raw + 7 * b + 3 * r);
      spec.reflectivity[b][r] = static_cast<std::uint8_t>((b * 32 + r) % 256);
    }
  }
  return spec;
}

}  // namespace lins::test
