// The LIO orchestration: extraction -> propagation to the scan end -> deskew with the prior ->
// iterated update -> divergence check -> deskew with the estimate -> composition -> re-anchor.
#include "lins/estimator/lidar_inertial_odometry.hpp"

#include <chrono>
#include <cmath>

#include "lins/estimator/imu_initializer.hpp"

namespace lins::estimator {
namespace {

using Clock = std::chrono::steady_clock;

std::int64_t elapsed_ns(Clock::time_point since) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - since).count();
}

ImuReading reading_of(const ImuSample& s) {
  ImuReading r;
  r.accel = Vec3(s.accel[0], s.accel[1], s.accel[2]);
  r.gyro = Vec3(s.gyro[0], s.gyro[1], s.gyro[2]);
  return r;
}

ImuReading lerp(const ImuReading& a, const ImuReading& b, double s) {
  ImuReading r;
  r.accel = a.accel + s * (b.accel - a.accel);
  r.gyro = a.gyro + s * (b.gyro - a.gyro);
  return r;
}

void copy_points(const FixedVector<FeaturePoint>& from, FixedVector<FeaturePoint>& to) {
  to.clear();
  for (const FeaturePoint& p : from) to.push_back(p);
}

bool finite_sample(const ImuSample& s) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(s.accel[static_cast<std::size_t>(i)]) ||
        !std::isfinite(s.gyro[static_cast<std::size_t>(i)])) {
      return false;
    }
  }
  return true;
}

}  // namespace

LidarExtrinsic extrinsic_from_config(const ExtrinsicConfig& c) {
  LidarExtrinsic e;
  Quat q(c.quaternion[3], c.quaternion[0], c.quaternion[1], c.quaternion[2]);
  e.r_bl = q.normalized().toRotationMatrix();
  e.t_bl = Vec3(c.translation[0], c.translation[1], c.translation[2]);
  return e;
}

ImuNoiseDensity noise_from_config(const ImuNoise& n) {
  return ImuNoiseDensity{n.accel_density, n.gyro_density, n.accel_bias_walk, n.gyro_bias_walk};
}

LidarInertialOdometry::LidarInertialOdometry(const Config& config, const LidarGeometry& geometry)
    : LidarInertialOdometry(config.extrinsic, config.imu.noise, geometry,
                            params_from_config(config.estimator)) {}

LidarInertialOdometry::LidarInertialOdometry(const ExtrinsicConfig& extrinsic,
                                             const ImuNoise& noise, const LidarGeometry& geometry,
                                             const EstimatorParams& params)
    : params_(params),
      extrinsic_(extrinsic_from_config(extrinsic)),
      extractor_(geometry, params.features, params.max_scan_points),
      filter_(params.filter, noise_from_config(noise), extrinsic_, extractor_.max_planes()),
      deskewer_(params.imu_buffer),
      imu_(params.imu_buffer),
      prev_edges_(extractor_.max_edges()),
      prev_planes_(extractor_.max_planes()),
      consistency_(params.filter.consistency_window, params.filter.max_mean_nis) {
  raw_.reserve(extractor_.max_edges(), extractor_.max_planes());
  deskewed_.reserve(extractor_.max_edges(), extractor_.max_planes());
}

void LidarInertialOdometry::process_imu(const ImuSample& sample) {
  ++counters_.imu_samples;
  if (!finite_sample(sample)) {
    ++counters_.imu_nonfinite;
    return;
  }
  if (last_imu_time_ != 0 && sample.time <= last_imu_time_) {
    ++counters_.imu_out_of_order;
    return;
  }
  last_imu_time_ = sample.time;
  const std::uint64_t before = imu_.overflows();
  imu_.push(sample);
  counters_.imu_overflow += imu_.overflows() - before;
}

void LidarInertialOdometry::step_imu(const ImuReading& next, TimeNs t_next) {
  const double dt = to_seconds(t_next - t_last_);
  if (dt > params_.max_imu_gap_s) ++counters_.imu_gaps;
  filter_.propagate(r_last_, next, dt);
  r_last_ = next;
  t_last_ = t_next;
  deskewer_.add(t_next, filter_.state().q.toRotationMatrix(), filter_.state().p);
}

void LidarInertialOdometry::propagate_to(TimeNs t_end) {
  while (!imu_.empty() && imu_.front().time <= t_end) {
    const ImuSample s = imu_.front();
    imu_.pop();
    if (s.time <= t_last_) continue;
    step_imu(reading_of(s), s.time);
  }
  if (t_last_ >= t_end) return;
  ImuReading r_end = r_last_;
  if (!imu_.empty()) {  // interpolate the reading at the scan boundary
    const ImuSample& nx = imu_.front();
    const double s = static_cast<double>(t_end - t_last_) / static_cast<double>(nx.time - t_last_);
    r_end = lerp(r_last_, reading_of(nx), s);
  } else {
    ++counters_.imu_missing_end;  // hold the last reading
  }
  step_imu(r_end, t_end);
}

OdometryResult LidarInertialOdometry::try_initialize(const Scan& scan, OdometryResult& result) {
  const TimeNs t_end = scan.end_time;
  const auto init = initialize_from_imu(imu_, t_end, params_.init, params_.filter);
  const TimeNs window = from_seconds(params_.init.window_s);
  while (!imu_.empty() && imu_.front().time < t_end - window) imu_.pop();
  if (!init) {
    result.status = OdometryStatus::kInitializing;
    result.pose_valid = false;
    return result;
  }
  // The IMU reading at t_end, interpolated between the samples around it.
  ImuReading r_end;
  bool have_before = false;
  while (!imu_.empty() && imu_.front().time <= t_end) {
    r_end = reading_of(imu_.front());
    have_before = true;
    const TimeNs t_before = imu_.front().time;
    imu_.pop();
    if (!imu_.empty() && imu_.front().time > t_end && have_before) {
      const double s =
          static_cast<double>(t_end - t_before) / static_cast<double>(imu_.front().time - t_before);
      r_end = lerp(r_end, reading_of(imu_.front()), s);
    }
  }
  initialized_ = true;
  t_last_ = t_end;
  r_last_ = r_end;
  filter_.reset(init->state, init->covariance);
  initial_cov_ = init->covariance;
  initial_cov_.block<3, 3>(kIdxV, kIdxV) = params_.filter.init_velocity_std_moving *
                                           params_.filter.init_velocity_std_moving *
                                           Mat3::Identity();
  last_good_ = init->state;
  consistent_ba_ = init->state.ba;
  consistent_bg_ = init->state.bg;
  inconsistent_run_ = 0;
  world_body_.setIdentity();
  world_body_.linear() = init->r_world_body;
  world_cov_.setZero();
  // The first scan is taken as undistorted (stationary or slow start).
  copy_points(raw_.sharp, deskewed_.sharp);
  copy_points(raw_.less_sharp, deskewed_.less_sharp);
  copy_points(raw_.flat, deskewed_.flat);
  copy_points(raw_.less_flat, deskewed_.less_flat);
  prepare_next_maps();
  result.status = OdometryStatus::kInitializing;
  result.pose_valid = true;
  fill_result(result);
  return result;
}

void LidarInertialOdometry::deskew_features(const Scan& scan, bool corrected) {
  if (!corrected) {
    deskewer_.prepare(extrinsic_);
    deskewer_.apply(raw_.sharp.span(), scan.start_time, deskewed_.sharp);
    deskewer_.apply(raw_.flat.span(), scan.start_time, deskewed_.flat);
    return;
  }
  // With the estimate: only the sets the next scan matches against (and the mapping stage
  // consumes); sharp / flat keep their prior deskew, used by this scan's update.
  deskewer_.prepare(extrinsic_, filter_.state().q.toRotationMatrix(), filter_.state().p);
  deskewer_.apply(raw_.less_sharp.span(), scan.start_time, deskewed_.less_sharp);
  deskewer_.apply(raw_.less_flat.span(), scan.start_time, deskewed_.less_flat);
}

void LidarInertialOdometry::compose_and_reanchor(OdometryResult& result) {
  const Mat3 r_w = world_body_.linear();
  const Mat3 r_rel = filter_.state().q.toRotationMatrix();
  const Vec3 p_rel = filter_.state().p;
  // First-order covariance of [dp (world), dtheta (body)] through the composition, with the
  // published covariance's cross terms (RobocentricIeskf::compose_published) and the model
  // error of this motion (published_covariance.hpp (c)).
  Mat6 jp = Mat6::Identity();
  jp.block<3, 3>(0, 3) = -r_w * skew(p_rel);
  jp.block<3, 3>(3, 3) = r_rel.transpose();
  Mat6 jr = Mat6::Identity();
  jr.block<3, 3>(0, 0) = r_w;
  const Mat6 model = model_error(params_.covariance, r_rel, p_rel);
  filter_.compose_published(jp, jr, model, world_cov_);
  const RelativeMotion m = filter_.reanchor();  // Eq. (19)
  // Eq. (20), written for T_w_b = (x_w^{b_k})^-1: T_w_{b_{k+1}} = T_w_{b_k} T_{b_k}^{b_{k+1}}.
  Eigen::Isometry3d rel = Eigen::Isometry3d::Identity();
  rel.linear() = m.r;
  rel.translation() = m.p;
  world_body_ = world_body_ * rel;
  world_body_.linear() = Quat(world_body_.linear()).normalized().toRotationMatrix();
  result.relative_pose = rel;
  result.relative_covariance = m.covariance + model;
}

void LidarInertialOdometry::update_published_covariance(const Scan& scan,
                                                        const OdometryResult& result) {
  // Issue 17 (published_covariance.hpp): the published covariance takes the lidar information
  // only from a trusted scan, deflated by N / N_eff, the residuals' chi-square and the NIS;
  // an inconsistent or flagged scan leaves it to the IMU. A reset restarted both covariances.
  if (result.status == OdometryStatus::kReset || result.inconsistent || scan.suspect) return;
  const UpdateInformation& u = filter_.last_update();
  filter_.apply_published_update(
      information_deflation(params_.covariance, u.reduced_chi2, consistency_.mean()));
}

void LidarInertialOdometry::prepare_next_maps() {
  const float voxel = params_.filter.neighbor_voxel;
  prev_edges_.build(deskewed_.less_sharp.span(), voxel);
  prev_planes_.build(deskewed_.less_flat.span(), voxel);
}

void LidarInertialOdometry::fill_result(OdometryResult& result) const {
  const LocalState& x = filter_.state();
  result.pose = world_body_;
  result.velocity = world_body_.linear() * x.v;
  result.accel_bias = x.ba;
  result.gyro_bias = x.bg;
  result.gravity_body = x.g;
  result.pose_covariance = world_cov_;
  result.lidar_in_body.linear() = extrinsic_.r_bl;
  result.lidar_in_body.translation() = extrinsic_.t_bl;
  result.features.sharp = static_cast<std::uint32_t>(raw_.sharp.size());
  result.features.less_sharp = static_cast<std::uint32_t>(raw_.less_sharp.size());
  result.features.flat = static_cast<std::uint32_t>(raw_.flat.size());
  result.features.less_flat = static_cast<std::uint32_t>(raw_.less_flat.size());
  result.deskewed = &deskewed_;
}

OdometryResult LidarInertialOdometry::process_scan(const Scan& scan) {
  const auto t_start = Clock::now();
  OdometryResult result;
  result.sequence = scan.sequence;
  result.time = scan.end_time;
  ++counters_.scans;
  if (initialized_ && scan.end_time <= t_last_) {
    ++counters_.rejected_scans;
    result.status = OdometryStatus::kReset;
    result.reset_reason = ResetReason::kTimeOrder;
    fill_result(result);
    return result;
  }
  auto t = Clock::now();
  extractor_.extract(scan.points, raw_);
  result.timings.extraction_ns = elapsed_ns(t);
  if (!initialized_) {
    try_initialize(scan, result);
    result.timings.total_ns = elapsed_ns(t_start);
    return result;
  }
  const TimeNs t_prev = t_last_;
  t = Clock::now();
  deskewer_.begin(t_last_);
  propagate_to(scan.end_time);
  result.timings.propagation_ns = elapsed_ns(t);

  t = Clock::now();
  deskew_features(scan, false);
  result.timings.deskew_ns = elapsed_ns(t);

  t = Clock::now();
  UpdateReport report;
  if (params_.filter.lidar_update) {
    report =
        filter_.update(deskewed_.sharp.span(), deskewed_.flat.span(), prev_edges_, prev_planes_);
  }
  result.timings.update_ns = elapsed_ns(t);

  result.reset_reason = check_divergence(report);
  const bool inconsistent =
      consistency_.add(report.nis, report.applied ? report.nis_dof : 0U);  // issue 7
  result.nis = report.applied ? report.nis : 0.0;
  result.mean_nis = consistency_.mean();
  // Flagged scans since the last one that passed the test (untested scans leave it unchanged).
  if (inconsistent) {
    ++inconsistent_run_;
  } else if (consistency_.passed()) {
    inconsistent_run_ = 0;
  }
  const std::uint32_t reset_after = params_.filter.inconsistent_reset_scans;
  if (result.reset_reason == ResetReason::kNone && reset_after > 0 &&
      inconsistent_run_ >= reset_after) {
    result.reset_reason = ResetReason::kInconsistent;
    result.inconsistent = true;
    ++counters_.inconsistent_scans;
    reset_to_consistent_biases(scan.end_time - t_prev);
    consistency_.clear();
    inconsistent_run_ = 0;
    result.status = OdometryStatus::kReset;
  } else if (result.reset_reason != ResetReason::kNone) {
    if (result.reset_reason == ResetReason::kNonFinite) ++counters_.nonfinite_resets;
    reset_to_last_good(scan.end_time - t_prev);
    consistency_.clear();
    inconsistent_run_ = 0;
    result.status = OdometryStatus::kReset;
  } else if (inconsistent) {
    // Lidar and IMU disagree scan after scan (wrong extrinsic, miscalibrated IMU): the update
    // is kept (the lidar usually still constrains the motion) but the pose is degraded.
    result.status = OdometryStatus::kDegraded;
    result.inconsistent = true;
    ++counters_.degenerate_scans;
    ++counters_.inconsistent_scans;
  } else if (!report.applied || report.degenerate_directions > 0) {
    result.status = OdometryStatus::kDegraded;
    ++counters_.degenerate_scans;
    if (!report.applied) ++counters_.insufficient_scans;
  } else {
    result.status = OdometryStatus::kTracking;
  }
  if (consistency_.passed()) {
    consistent_ba_ = filter_.state().ba;
    consistent_bg_ = filter_.state().bg;
  }
  const bool degenerate = result.status == OdometryStatus::kDegraded;
  downgrade_unverified(scan, result);
  update_published_covariance(scan, result);

  t = Clock::now();
  deskew_features(scan, true);
  result.timings.deskew_ns += elapsed_ns(t);

  t = Clock::now();
  const Eigen::Isometry3d world_before = world_body_;
  const Mat6 cov_before = world_cov_;
  compose_and_reanchor(result);
  guard_world_pose(world_before, cov_before, result);
  if (result.status != OdometryStatus::kReset) last_good_ = filter_.state();
  prepare_next_maps();
  result.timings.composition_ns = elapsed_ns(t);

  result.pose_valid = true;
  result.iterations = report.iterations;
  result.converged = report.converged;
  result.rms_residual = report.rms_residual;
  result.features.edge_matches = report.edge_matches;
  result.features.plane_matches = report.plane_matches;
  result.degeneracy.degenerate = degenerate;  // the geometry's verdict, not the flags'
  result.degeneracy.directions = report.applied ? report.degenerate_directions : 6;
  result.degeneracy.eigenvalues = report.eigenvalues;
  result.degeneracy.weakest_direction = report.weakest_direction;
  fill_result(result);
  result.timings.total_ns = elapsed_ns(t_start);
  return result;
}

}  // namespace lins::estimator
