// Fixed-size lidar data shared by the drivers, the scan assembler and the estimator.
#pragma once

#include <array>
#include <cstdint>

#include "lins/common/time.hpp"

namespace lins {

enum class LidarModel : std::uint8_t { kVlp16, kVlp16HiRes, kRs16 };
enum class ReturnMode : std::uint8_t { kStrongest, kLast, kDual, kUnknown };

/// The one name of each model: lidar.model's values, the tools' summaries, lins-sim's metadata.
[[nodiscard]] constexpr const char* to_string(LidarModel m) noexcept {
  switch (m) {
    case LidarModel::kVlp16:
      return "vlp16";
    case LidarModel::kVlp16HiRes:
      return "vlp16_hires";
    case LidarModel::kRs16:
      return "rs16";
  }
  return "unknown";
}

/// Return-type flags of a point (dual mode may tag a point as both).
inline constexpr std::uint8_t kReturnStrongest = 0x1;
inline constexpr std::uint8_t kReturnLast = 0x2;

/// One decoded return. 28 bytes, trivially copyable.
struct LidarPoint {
  float x = 0.F;          ///< metres, sensor frame: x forward, y left, z up (REP-103)
  float y = 0.F;
  float z = 0.F;
  float range = 0.F;      ///< metres, as measured (before vertical-offset correction)
  float intensity = 0.F;  ///< calibrated reflectivity 0..255
  /// Nanoseconds: in PacketPoints, the firing's offset from the packet stamp;
  /// in a Scan, the offset from Scan::start_time.
  std::int32_t time_ns = 0;
  std::uint16_t azimuth_cdeg = 0;  ///< interpolated firing azimuth, 0.01 deg, 0..35999, clockwise from x seen from above
  std::uint8_t ring = 0;           ///< 0 = lowest beam
  std::uint8_t return_flags = 0;   ///< kReturnStrongest | kReturnLast
};

/// How a packet's sensor time is expressed.
struct LidarStamp {
  enum class Kind : std::uint8_t {
    kMicrosPastHour,  ///< Velodyne: microseconds past the top of the hour; the hour comes from the receive clock
    kUtcNs,           ///< RoboSense: full calendar time in the header, converted to ns since the epoch
  };
  Kind kind = Kind::kMicrosPastHour;
  std::uint32_t us_past_hour = 0;
  TimeNs utc_ns = 0;
};

/// All points of one data packet (Velodyne 12 blocks x 32 records = 384; RS-16 the same).
struct PacketPoints {
  static constexpr std::size_t kCapacity = 384;
  LidarModel model = LidarModel::kVlp16;
  ReturnMode return_mode = ReturnMode::kUnknown;
  LidarStamp stamp{};
  std::uint16_t first_azimuth_cdeg = 0;  ///< azimuth of block 0
  std::uint16_t last_azimuth_cdeg = 0;   ///< azimuth of the last valid block
  std::uint16_t count = 0;               ///< valid entries in `points`
  std::uint16_t bad_blocks = 0;          ///< blocks rejected (bad flag / azimuth), counted not decoded
  std::uint16_t filtered_points = 0;     ///< returns dropped as zero / out of [min,max] range
  std::uint32_t duration_ns = 0;         ///< time covered by the packet's firings
  std::array<LidarPoint, kCapacity> points{};
};

/// Sensor geometry as reported by the driver's calibration. The estimator reads ring
/// count and elevations from here, never from hard-coded constants.
struct LidarGeometry {
  static constexpr std::size_t kMaxRings = 32;
  LidarModel model = LidarModel::kVlp16;
  std::uint8_t rings = 16;
  std::array<float, kMaxRings> ring_elevation_rad{};  ///< indexed by ring, ascending
  float firing_period_s = 55.296e-6F;  ///< one firing sequence (all lasers) in seconds
  float nominal_rpm = 600.F;
};

}  // namespace lins
