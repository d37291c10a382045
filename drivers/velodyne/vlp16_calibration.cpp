#include "drivers/velodyne/vlp16_calibration.hpp"

#include <numbers>

#include "lins/common/angles.hpp"

namespace lins {
namespace {

// Elevations in degrees in laser-id order (wire-formats.md §1.3).
constexpr std::array<double, kVlp16Lasers> kVlp16ElevationDeg = {
    -15.0, 1.0, -13.0, 3.0, -11.0, 5.0, -9.0, 7.0, -7.0, 9.0, -5.0, 11.0, -3.0, 13.0, -1.0, 15.0};
// Hi-Res angles are exact thirds of a degree.
constexpr std::array<double, kVlp16Lasers> kHiResElevationDeg = {
    -30.0 / 3, 2.0 / 3,  -26.0 / 3, 6.0 / 3,  -22.0 / 3, 10.0 / 3, -18.0 / 3, 14.0 / 3,
    -14.0 / 3, 18.0 / 3, -10.0 / 3, 22.0 / 3, -6.0 / 3,  26.0 / 3, -2.0 / 3,  30.0 / 3};
// Vertical corrections in millimetres, from the manuals' Table 9-1.
constexpr std::array<double, kVlp16Lasers> kVlp16VerticalMm = {
    11.2, -0.7, 9.7, -2.2, 8.1, -3.7, 6.6, -5.1, 5.1, -6.6, 3.7, -8.1, 2.2, -9.7, 0.7, -11.2};
constexpr std::array<double, kVlp16Lasers> kHiResVerticalMm = {
    7.4, -0.9, 6.5, -1.8, 5.5, -2.7, 4.6, -3.7, 3.7, -4.6, 2.7, -5.5, 1.8, -6.5, 0.9, -7.4};

bool is_hires(LidarModel model) noexcept {
  return model == LidarModel::kVlp16HiRes;
}

}  // namespace

double vlp16_nominal_elevation_deg(LidarModel model, std::size_t laser) noexcept {
  return is_hires(model) ? kHiResElevationDeg[laser % kVlp16Lasers]
                         : kVlp16ElevationDeg[laser % kVlp16Lasers];
}

double vlp16_nominal_vertical_offset_m(LidarModel model, std::size_t laser) noexcept {
  const double mm = is_hires(model) ? kHiResVerticalMm[laser % kVlp16Lasers]
                                    : kVlp16VerticalMm[laser % kVlp16Lasers];
  return mm * 1e-3;
}

Vlp16Calibration vlp16_factory_calibration(LidarModel model) noexcept {
  Vlp16Calibration cal;
  cal.model = is_hires(model) ? LidarModel::kVlp16HiRes : LidarModel::kVlp16;
  for (std::size_t id = 0; id < kVlp16Lasers; ++id) {
    cal.lasers[id].elevation_rad = vlp16_nominal_elevation_deg(cal.model, id) * kDegToRad;
    cal.lasers[id].vertical_offset_m = vlp16_nominal_vertical_offset_m(cal.model, id);
    cal.lasers[id].ring = kVlp16LaserToRing[id];
  }
  return cal;
}

std::optional<Vlp16Calibration> vlp16_custom_calibration(
    LidarModel model, const std::array<double, kVlp16Lasers>& elevation_rad,
    const std::array<double, kVlp16Lasers>& vertical_offset_m) noexcept {
  Vlp16Calibration cal;
  cal.model = model;
  for (std::size_t id = 0; id < kVlp16Lasers; ++id) {
    std::size_t rank = 0;
    for (std::size_t other = 0; other < kVlp16Lasers; ++other) {
      if (other != id && elevation_rad[other] == elevation_rad[id]) {
        return std::nullopt;
      }
      rank += elevation_rad[other] < elevation_rad[id] ? 1U : 0U;
    }
    cal.lasers[id] = {elevation_rad[id], vertical_offset_m[id], static_cast<std::uint8_t>(rank)};
  }
  return cal;
}

LidarGeometry vlp16_geometry(const Vlp16Calibration& calibration, float nominal_rpm) noexcept {
  LidarGeometry g;
  g.model = calibration.model;
  g.rings = static_cast<std::uint8_t>(kVlp16Lasers);
  for (const auto& laser : calibration.lasers) {
    g.ring_elevation_rad[laser.ring] = static_cast<float>(laser.elevation_rad);
  }
  g.firing_period_s = static_cast<float>(kVlp16SequencePeriodNs) * 1e-9F;
  g.nominal_rpm = nominal_rpm;
  return g;
}

}  // namespace lins
