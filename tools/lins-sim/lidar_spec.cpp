#include "tools/lins-sim/lidar_spec.hpp"

#include <numbers>

#include "drivers/robosense/rs16_timing.hpp"
#include "drivers/velodyne/vlp16_calibration.hpp"
#include "drivers/velodyne/vlp16_timing.hpp"
#include "lins/common/angles.hpp"

namespace lins::sim {

LidarSensorSpec vlp16_spec(bool dual, LidarModel model) {
  LidarSensorSpec s;
  const Vlp16Calibration cal = vlp16_factory_calibration(model);
  s.model = cal.model;  // kVlp16 or kVlp16HiRes (same timing, 2 mm LSB)
  s.dual = dual;
  for (std::size_t i = 0; i < 16; ++i) {
    s.elevation_rad[i] = cal.lasers[i].elevation_rad;
    s.vertical_offset_m[i] = cal.lasers[i].vertical_offset_m;
  }
  s.firing_ns = kVlp16FiringIntervalNs;
  s.sequence_ns = kVlp16SequencePeriodNs;
  s.sequences_per_packet = dual ? 12 : 24;
  s.distance_unit_m = 0.002;
  s.range_sigma_m = 0.015;  // datasheet: +-3 cm typical accuracy
  return s;
}

LidarSensorSpec rs16_spec(bool dual) {
  LidarSensorSpec s;
  s.model = LidarModel::kRs16;
  s.dual = dual;
  for (std::size_t i = 0; i < 8; ++i) {
    s.elevation_rad[i] = (-15.0 + 2.0 * static_cast<double>(i)) * kDegToRad;     // ch1..8: -15..-1
    s.elevation_rad[i + 8] = (15.0 - 2.0 * static_cast<double>(i)) * kDegToRad;  // ch9..16: +15..+1
  }
  s.horizontal_offset_m = 0.03825;
  const auto c = rs16_timing_constants(Rs16Timing::kStandard);
  s.firing_ns = c.firing_ns;
  s.sequence_ns = c.sequence_ns;
  s.sequences_per_packet = dual ? 12 : 24;
  s.distance_unit_m = 0.005;
  s.max_range_m = 150.0;
  s.range_sigma_m = 0.02;    // datasheet: +-2 cm typical accuracy
  s.sensor_ip = 0xC0A801C8;  // 192.168.1.200
  s.host_ip = 0xC0A80166;    // 192.168.1.102
  s.data_port = 6699;
  s.aux_port = 7788;
  return s;
}

LidarSensorSpec lidar_sensor_spec(LidarModel model, bool dual) {
  return model == LidarModel::kRs16 ? rs16_spec(dual) : vlp16_spec(dual, model);
}

}  // namespace lins::sim
