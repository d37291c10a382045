#include "lins/estimator/imu_initializer.hpp"

#include <cmath>

namespace lins::estimator {

Mat3 roll_pitch_from_specific_force(const Vec3& f) {
  const double roll = std::atan2(f.y(), f.z());
  const double pitch = std::atan2(-f.x(), std::sqrt(f.y() * f.y() + f.z() * f.z()));
  return (Eigen::AngleAxisd(pitch, Vec3::UnitY()) * Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

std::optional<ImuInitialization> initialize_from_imu(const nav::ImuRing& imu, TimeNs t_end,
                                                     const InitParams& init,
                                                     const FilterParams& filter) {
  const TimeNs window = from_seconds(init.window_s);
  if (imu.empty() || imu.front().time > t_end - window + window / 10) return std::nullopt;
  Vec3 sa = Vec3::Zero(), sg = Vec3::Zero(), sa2 = Vec3::Zero(), sg2 = Vec3::Zero();
  double n = 0.0;
  for (std::size_t i = 0; i < imu.size(); ++i) {
    const ImuSample& s = imu[i];
    if (s.time < t_end - window || s.time > t_end) continue;
    const Vec3 a(s.accel[0], s.accel[1], s.accel[2]);
    const Vec3 g(s.gyro[0], s.gyro[1], s.gyro[2]);
    sa += a;
    sg += g;
    sa2 += a.cwiseProduct(a);
    sg2 += g.cwiseProduct(g);
    n += 1.0;
  }
  if (n < 10.0) return std::nullopt;
  const Vec3 ma = sa / n, mg = sg / n;
  const double accel_std = std::sqrt(std::max(0.0, (sa2 / n - ma.cwiseProduct(ma)).sum()));
  const double gyro_std = std::sqrt(std::max(0.0, (sg2 / n - mg.cwiseProduct(mg)).sum()));
  const Vec3 ba(init.accel_bias[0], init.accel_bias[1], init.accel_bias[2]);
  const Vec3 f = ma - ba;
  if (std::fabs(f.norm() - init.gravity) > 0.1 * init.gravity) return std::nullopt;

  ImuInitialization out;
  out.accel_std = accel_std;
  out.gyro_std = gyro_std;
  out.stationary = accel_std < init.stationary_accel_std && gyro_std < init.stationary_gyro_std;
  out.r_world_body = roll_pitch_from_specific_force(f);
  out.state.ba = ba;
  out.state.bg = out.stationary ? mg : Vec3::Zero();
  out.state.g = out.r_world_body.transpose() * Vec3(0.0, 0.0, -init.gravity);
  const double sv = out.stationary ? filter.init_velocity_std : filter.init_velocity_std_moving;
  const double sbg = out.stationary ? filter.init_gyro_bias_std : filter.init_gyro_bias_std_moving;
  out.covariance.block<3, 3>(kIdxV, kIdxV) = sv * sv * Mat3::Identity();
  out.covariance.block<3, 3>(kIdxBa, kIdxBa) =
      filter.init_accel_bias_std * filter.init_accel_bias_std * Mat3::Identity();
  out.covariance.block<3, 3>(kIdxBg, kIdxBg) = sbg * sbg * Mat3::Identity();
  const double sgrav = out.stationary ? filter.init_gravity_std : filter.init_gravity_std_moving;
  out.covariance.block<3, 3>(kIdxG, kIdxG) = sgrav * sgrav * Mat3::Identity();
  return out;
}

}  // namespace lins::estimator
