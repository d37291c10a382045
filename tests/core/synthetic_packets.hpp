// Synthetic lidar packets for the scan-assembler tests and benchmark: a 16-ring sensor
// spinning at `rpm`, one firing sequence ("column") every 55.296 us, filled directly into
// PacketPoints (no driver code). Columns carry an exact integer azimuth so tests can compute
// which revolution each point belongs to.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "lins/common/lidar_types.hpp"
#include "lins/common/time.hpp"

namespace lins::test {

struct SyntheticLidar {
  double rpm = 600.0;
  int start_cdeg = 0;  ///< unwrapped azimuth of column 0, 0.01 deg
  TimeNs t0 = 1'700'000'000'000'000'000;
  bool dual = false;  ///< dual return: 12 columns per packet, block pairs
  static constexpr int kRings = 16;
  static constexpr TimeNs kColumnNs = 55'296;
  static constexpr TimeNs kFiringNs = 2'304;

  [[nodiscard]] int columns_per_packet() const { return dual ? 12 : 24; }
  /// Unwrapped integer azimuth of a column (monotonic).
  [[nodiscard]] std::int64_t unwrapped_cdeg(std::int64_t column) const {
    const double step = rpm / 60.0 * 36000.0 * 1e-9 * static_cast<double>(kColumnNs);
    return start_cdeg + std::llround(static_cast<double>(column) * step);
  }
  /// Revolution index of a column for a cut at `cut_cdeg` (floor division).
  [[nodiscard]] std::int64_t revolution(std::int64_t column, int cut_cdeg) const {
    const std::int64_t u = unwrapped_cdeg(column) - cut_cdeg;
    return u >= 0 ? u / 36000 : -((-u + 35999) / 36000);
  }
  [[nodiscard]] TimeNs packet_time(std::int64_t packet) const {
    return t0 + packet * columns_per_packet() * kColumnNs;
  }

  /// Fills packet number `packet` (its stamp = packet_time(packet)).
  void fill(std::int64_t packet, PacketPoints& out) const {
    out.model = LidarModel::kVlp16;
    out.return_mode = dual ? ReturnMode::kDual : ReturnMode::kStrongest;
    out.count = 0;
    out.duration_ns = static_cast<std::uint32_t>(columns_per_packet() * kColumnNs);
    const std::int64_t first = packet * columns_per_packet();
    auto add = [&](int c, int ring, std::uint8_t flags) {
      LidarPoint& p = out.points[out.count++];
      const std::int64_t col = first + c;
      p.azimuth_cdeg = static_cast<std::uint16_t>(unwrapped_cdeg(col) % 36000);
      p.ring = static_cast<std::uint8_t>(ring);
      p.time_ns = static_cast<std::int32_t>(c * kColumnNs + ring * kFiringNs);
      p.range = 10.0F + static_cast<float>(ring);
      p.x = static_cast<float>(col);  // identifies the column in tests
      p.y = static_cast<float>(ring);
      p.return_flags = flags;
    };
    if (!dual) {
      for (int c = 0; c < 24; ++c) {
        for (int r = 0; r < kRings; ++r) add(c, r, kReturnStrongest);
      }
    } else {
      for (int pair = 0; pair < 6; ++pair) {  // block 2k: strongest of columns 2k,2k+1; 2k+1: last
        for (std::uint8_t flags : {kReturnStrongest, kReturnLast}) {
          for (int c = 2 * pair; c < 2 * pair + 2; ++c) {
            for (int r = 0; r < kRings; ++r) add(c, r, flags);
          }
        }
      }
    }
    out.first_azimuth_cdeg = out.points[0].azimuth_cdeg;
    out.last_azimuth_cdeg = out.points[out.count - 1].azimuth_cdeg;
  }
};

}  // namespace lins::test
