// VLP-16 / Puck LITE and Puck Hi-Res laser calibration (wire-formats.md §1.3): elevation and
// vertical offset per laser id (packet order), the laser -> ring mapping (ring 0 = lowest) and
// the LidarGeometry the estimator reads.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "drivers/velodyne/vlp16_timing.hpp"
#include "lins/common/lidar_types.hpp"

namespace lins {

struct Vlp16LaserCalibration {
  double elevation_rad = 0.0;      ///< vertical angle, positive up
  double vertical_offset_m = 0.0;  ///< added to z after the spherical conversion (manual 9.x)
  std::uint8_t ring = 0;           ///< rank of the elevation, 0 = lowest
};

/// Per-laser calibration, indexed by laser id 0..15 (= record index mod 16).
struct Vlp16Calibration {
  LidarModel model = LidarModel::kVlp16;
  std::array<Vlp16LaserCalibration, kVlp16Lasers> lasers{};
};

/// laser id -> ring for both VLP-16 and Hi-Res: even ids point down (ring id/2), odd ids up.
inline constexpr std::array<std::uint8_t, kVlp16Lasers> kVlp16LaserToRing = {
    0, 8, 1, 9, 2, 10, 3, 11, 4, 12, 5, 13, 6, 14, 7, 15};

/// Nominal elevation in degrees of a laser id for a VLP-16 family model.
/// VLP-16 / Puck LITE: -15..+15 in 2 deg steps; Puck Hi-Res: -10..+10 in 4/3 deg steps.
[[nodiscard]] double vlp16_nominal_elevation_deg(LidarModel model, std::size_t laser) noexcept;

/// Manual vertical correction of a laser id in metres (Table 9-1 of the respective manual).
[[nodiscard]] double vlp16_nominal_vertical_offset_m(LidarModel model, std::size_t laser) noexcept;

/// The factory calibration of `model` (kVlp16 or kVlp16HiRes; anything else yields kVlp16).
[[nodiscard]] Vlp16Calibration vlp16_factory_calibration(LidarModel model) noexcept;

/// Builds a calibration from explicit per-laser angles and offsets (e.g. a calibration file);
/// rings are the rank of the elevation. Returns nullopt when two lasers share one elevation.
[[nodiscard]] std::optional<Vlp16Calibration> vlp16_custom_calibration(
    LidarModel model, const std::array<double, kVlp16Lasers>& elevation_rad,
    const std::array<double, kVlp16Lasers>& vertical_offset_m) noexcept;

/// The geometry (ring elevations ascending, firing period, nominal rpm) of a calibration.
[[nodiscard]] LidarGeometry vlp16_geometry(const Vlp16Calibration& calibration,
                                           float nominal_rpm = 600.F) noexcept;

}  // namespace lins
