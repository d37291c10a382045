#include "tests/estimator/lio_harness.hpp"

#include <cmath>
#include <random>

#include "lins/nav/so3.hpp"

namespace lins::estimator::test {

Eigen::Isometry3d rig_extrinsic() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(1.5707963267948966, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(-0.02, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.35, -0.12, 0.55);
  return T;
}

ExtrinsicConfig to_config(const Eigen::Isometry3d& lidar_in_body) {
  ExtrinsicConfig c;
  const Eigen::Quaterniond q(lidar_in_body.linear());
  c.quaternion = {q.x(), q.y(), q.z(), q.w()};
  c.translation = {lidar_in_body.translation().x(), lidar_in_body.translation().y(),
                   lidar_in_body.translation().z()};
  return c;
}

Sequence make_sequence(const Scene& scene, const SequenceSpec& spec,
                       const Eigen::Isometry3d& lidar_in_body) {
  Sequence seq;
  seq.trajectory = vehicle_trajectory(spec.t_move, spec.speed, spec.wiggle);
  seq.lidar_in_body = lidar_in_body;
  std::mt19937 rng(spec.seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const int n_imu = static_cast<int>(spec.duration_s * spec.imu_rate) + 10;
  seq.imu.reserve(static_cast<std::size_t>(n_imu));
  for (int i = 0; i < n_imu; ++i) {
    ImuSample s = seq.trajectory.imu(i / spec.imu_rate, seq.base_ns);
    for (std::size_t k = 0; k < 3; ++k) {
      s.accel[k] += spec.accel_bias(static_cast<int>(k)) + spec.accel_noise * n01(rng);
      s.gyro[k] += spec.gyro_noise * n01(rng);
    }
    s.packet_counter = static_cast<std::uint32_t>(i);
    seq.imu.push_back(s);
  }
  const LidarGeometry geometry = vlp16_geometry();
  RenderOptions opt;
  opt.range_noise_std = spec.range_noise;
  const int n_scans = static_cast<int>(spec.duration_s * 10.0);
  seq.scans.reserve(static_cast<std::size_t>(n_scans));
  for (int k = 0; k < n_scans; ++k) {
    seq.scans.push_back(render_scan(scene, seq.trajectory, lidar_in_body, geometry, 0.1 * k,
                                    seq.base_ns, static_cast<std::uint64_t>(k), opt, rng));
  }
  for (RenderedScan& s : seq.scans) s.rebind();
  return seq;
}

RunSummary run_lio(const Sequence& seq, LidarInertialOdometry& lio) {
  return run_lio(seq, lio, [](ImuSample&) {});
}

void score(const Sequence& seq, RunSummary& summary) {
  bool have_origin = false;
  Eigen::Isometry3d world_lio = Eigen::Isometry3d::Identity();  // T_simworld_lioworld
  Eigen::Vector3d last_p = Eigen::Vector3d::Zero();
  for (const OdometryResult& r : summary.results) {
    switch (r.status) {
      case OdometryStatus::kInitializing:
        ++summary.initializing;
        break;
      case OdometryStatus::kTracking:
        ++summary.tracking;
        break;
      case OdometryStatus::kDegraded:
        ++summary.degenerate;
        break;
      case OdometryStatus::kReset:
        ++summary.resets;
        break;
    }
    if (!r.pose_valid) continue;
    const double t = static_cast<double>(r.time - seq.base_ns) * 1e-9;
    const Eigen::Isometry3d gt = seq.trajectory.pose(t);
    if (!have_origin) {
      const Eigen::Matrix3d R = gt.linear();
      const double yaw = std::atan2(R(1, 0), R(0, 0));
      world_lio.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      world_lio.translation() = gt.translation();
      have_origin = true;
      last_p = gt.translation();
    }
    summary.distance += (gt.translation() - last_p).norm();
    last_p = gt.translation();
    const Eigen::Isometry3d gt_lio = world_lio.inverse() * gt;
    const double et = (gt_lio.translation() - r.pose.translation()).norm();
    summary.max_translation_error = std::max(summary.max_translation_error, et);
    summary.final_translation_error = et;
    summary.final_rotation_error =
        nav::log_so3(gt_lio.linear().transpose() * r.pose.linear()).norm();
  }
}

const Sequence& courtyard_sequence() {
  static const Sequence seq = [] {
    SequenceSpec spec;
    spec.duration_s = 6.0;
    spec.accel_noise = 0.02;
    spec.gyro_noise = 0.002;
    return make_sequence(courtyard_scene(), spec, rig_extrinsic());
  }();
  return seq;
}

}  // namespace lins::estimator::test
