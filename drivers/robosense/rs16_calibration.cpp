#include "drivers/robosense/rs16_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "lins/common/angles.hpp"

namespace lins {

namespace {

[[nodiscard]] bool valid_angle(double deg) noexcept {
  return std::isfinite(deg) && std::abs(deg) <= 90.0;
}

}  // namespace

Rs16Calibration::Rs16Calibration() noexcept : angle_deg_(rs16::kNominalVerticalDeg) {
  update_derived();
}

Rs16Calibration Rs16Calibration::from_options(std::span<const double> deg,
                                              double distance_resolution_m) {
  Rs16Calibration cal;
  if (!deg.empty()) {
    if (deg.size() != rs16::kChannels) {
      throw std::invalid_argument("lidar.vertical_angles_deg: RS-16 needs 16 angles, got " +
                                  std::to_string(deg.size()));
    }
    if (!cal.set_vertical_angles_deg(std::span<const double, rs16::kChannels>(deg.data(), 16),
                                     Rs16CalibrationSource::kConfig)) {
      throw std::invalid_argument("lidar.vertical_angles_deg: angles must be within +-90 deg");
    }
  }
  if (!cal.set_distance_resolution(distance_resolution_m)) {
    throw std::invalid_argument("lidar.rs16_distance_resolution must be 0.005 or 0.01, got " +
                                std::to_string(distance_resolution_m));
  }
  return cal;
}

Rs16DifopApplied Rs16Calibration::apply_difop(const Rs16DeviceInfo& info) noexcept {
  Rs16DifopApplied applied;
  difop_seen_ = true;
  rpm_ = info.rpm == 0 ? rs16::kDefaultRpm : static_cast<double>(info.rpm);
  if (info.return_mode != ReturnMode::kUnknown) {
    return_mode_ = info.return_mode;
    applied.return_mode = true;
  }
  if (info.angle_status == Rs16AngleTableStatus::kValid) {
    applied.angles =
        set_vertical_angles_deg(info.vertical_angles_deg, Rs16CalibrationSource::kDifop);
  }
  return applied;
}

bool Rs16Calibration::set_vertical_angles_deg(std::span<const double, rs16::kChannels> deg,
                                              Rs16CalibrationSource source) noexcept {
  if (!std::all_of(deg.begin(), deg.end(), valid_angle)) {
    return false;
  }
  std::copy(deg.begin(), deg.end(), angle_deg_.begin());
  source_ = source;
  update_derived();
  return true;
}

bool Rs16Calibration::set_distance_resolution(double metres_per_lsb) noexcept {
  if (metres_per_lsb != 0.005 && metres_per_lsb != 0.01) {
    return false;
  }
  resolution_m_ = metres_per_lsb;
  return true;
}

void Rs16Calibration::update_derived() noexcept {
  std::array<std::uint8_t, rs16::kChannels> order{};
  std::iota(order.begin(), order.end(), std::uint8_t{0});
  std::stable_sort(order.begin(), order.end(), [this](std::uint8_t a, std::uint8_t b) {
    return angle_deg_[a] < angle_deg_[b];
  });
  for (std::size_t rank = 0; rank < rs16::kChannels; ++rank) {
    ring_[order[rank]] = static_cast<std::uint8_t>(rank);
  }
  for (std::size_t ch = 0; ch < rs16::kChannels; ++ch) {
    sin_[ch] = std::sin(angle_deg_[ch] * kDegToRad);
    cos_[ch] = std::cos(angle_deg_[ch] * kDegToRad);
  }
}

LidarGeometry Rs16Calibration::geometry(Rs16Timing timing) const noexcept {
  LidarGeometry g;
  g.model = LidarModel::kRs16;
  g.rings = static_cast<std::uint8_t>(rs16::kChannels);
  for (std::size_t ch = 0; ch < rs16::kChannels; ++ch) {
    g.ring_elevation_rad[ring_[ch]] = static_cast<float>(angle_deg_[ch] * kDegToRad);
  }
  g.firing_period_s = static_cast<float>(rs16_timing_constants(timing).sequence_ns) * 1e-9F;
  g.nominal_rpm = static_cast<float>(rpm_);
  return g;
}

}  // namespace lins
