// RS-LiDAR-16 calibration: vertical angle per channel (packet order), ring mapping, distance
// resolution, return mode and rpm. Angles come from DIFOP when its table is valid, else from the
// configured fallback (lidar.vertical_angles_deg), else the nominal table (wire-formats.md §2.5).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "drivers/robosense/rs16_difop.hpp"
#include "drivers/robosense/rs16_layout.hpp"
#include "drivers/robosense/rs16_timing.hpp"
#include "lins/common/lidar_types.hpp"

namespace lins {

enum class Rs16CalibrationSource : std::uint8_t { kNominal, kConfig, kDifop };

/// What apply_difop() took from a DIFOP packet.
struct Rs16DifopApplied {
  bool angles = false;       ///< the angle table was valid and adopted
  bool return_mode = false;  ///< byte 300 was a known code
};

class Rs16Calibration {
 public:
  /// Nominal angles, 0.5 cm resolution, 600 rpm, single strongest return assumed.
  Rs16Calibration() noexcept;

  /// Start-up: angles from `vertical_angles_deg` (16 values, packet order; empty = nominal) and
  /// `distance_resolution_m` (0.005 or 0.01). Throws std::invalid_argument on bad values, naming
  /// the configuration keys they come from (lidar.vertical_angles_deg,
  /// lidar.rs16_distance_resolution).
  static Rs16Calibration from_options(std::span<const double> vertical_angles_deg,
                                      double distance_resolution_m);

  /// Takes rpm (0 -> 600), the return mode (if byte 300 is 0x00/0x01/0x02) and the angle table
  /// (if valid; otherwise the current angles stay).
  Rs16DifopApplied apply_difop(const Rs16DeviceInfo& info) noexcept;

  /// Replaces the angles if all are finite and within +-90 deg; returns whether it did.
  bool set_vertical_angles_deg(std::span<const double, rs16::kChannels> deg,
                               Rs16CalibrationSource source) noexcept;
  /// 0.005 or 0.01 m per LSB; returns false (unchanged) otherwise.
  bool set_distance_resolution(double metres_per_lsb) noexcept;
  void set_return_mode(ReturnMode mode) noexcept { return_mode_ = mode; }

  [[nodiscard]] Rs16CalibrationSource source() const noexcept { return source_; }
  [[nodiscard]] bool difop_seen() const noexcept { return difop_seen_; }
  [[nodiscard]] double vertical_angle_deg(std::size_t ch) const noexcept { return angle_deg_[ch]; }
  [[nodiscard]] double sin_vertical(std::size_t ch) const noexcept { return sin_[ch]; }
  [[nodiscard]] double cos_vertical(std::size_t ch) const noexcept { return cos_[ch]; }
  /// Ring of a channel: rank of its angle, 0 = lowest (ties keep packet order).
  [[nodiscard]] std::uint8_t ring(std::size_t ch) const noexcept { return ring_[ch]; }
  [[nodiscard]] double distance_resolution_m() const noexcept { return resolution_m_; }
  [[nodiscard]] ReturnMode return_mode() const noexcept { return return_mode_; }
  [[nodiscard]] bool dual_return() const noexcept { return return_mode_ == ReturnMode::kDual; }
  [[nodiscard]] double rpm() const noexcept { return rpm_; }

  [[nodiscard]] LidarGeometry geometry(Rs16Timing timing = Rs16Timing::kStandard) const noexcept;

 private:
  void update_derived() noexcept;

  std::array<double, rs16::kChannels> angle_deg_{};
  std::array<double, rs16::kChannels> sin_{};
  std::array<double, rs16::kChannels> cos_{};
  std::array<std::uint8_t, rs16::kChannels> ring_{};
  double resolution_m_ = 0.005;
  double rpm_ = rs16::kDefaultRpm;
  ReturnMode return_mode_ = ReturnMode::kStrongest;
  Rs16CalibrationSource source_ = Rs16CalibrationSource::kNominal;
  bool difop_seen_ = false;
};

}  // namespace lins
