#include "processing_chain.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "lins/trajectory/pose_covariance.hpp"
#include "lins/trajectory/tum.hpp"

namespace lins::app {

TumWriter::TumWriter(const std::string& path) : out_(path) {}

void TumWriter::write(TimeNs t, const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  trajectory::LineBuffer line;
  out_.write(line.data(), trajectory::format_tum_line(t, p, q, line));
  ++lines_;
}

PoseCovarianceWriter::PoseCovarianceWriter(const std::string& path) : out_(path) {}

void PoseCovarianceWriter::write(TimeNs t, PoseStatus status,
                                 const Eigen::Matrix<double, 6, 6>& c) {
  trajectory::LineBuffer line;
  out_.write(line.data(), trajectory::format_covariance_line(t, status, c, line));
}

EstimationChain::EstimationChain(const Config& config, const LidarGeometry& geometry)
    : lio_(config, geometry),
      mapper_(config.mapping.enabled ? std::make_unique<mapping::MapRefiner>(
                                           mapping::params_from_config(config.mapping))
                                     : nullptr),
      job_(lio_.params().max_scan_points) {}

std::optional<OdometryUpdate> EstimationChain::process_odometry(const Scan& scan, ScanRecord& rec,
                                                                MappingJob& job) {
  const estimator::OdometryResult r = lio_.process_scan(scan);
  rec.timings = r.timings;
  rec.features = r.features;
  rec.iterations = r.iterations;
  rec.degenerate = r.degeneracy.degenerate;
  rec.reset = r.status == estimator::OdometryStatus::kReset;
  rec.converged = r.converged;
  if (!r.pose_valid) return std::nullopt;

  // The deskewed features, lidar frame -> IMU body frame at the scan end.
  job.time = r.time;
  job.odometry_pose = r.pose;
  job.edges_body.clear();
  job.planes_body.clear();
  if (r.deskewed != nullptr) {
    const Eigen::Isometry3f t = r.lidar_in_body.cast<float>();
    for (const auto& f : r.deskewed->less_sharp)
      job.edges_body.push_back(t * Eigen::Vector3f(f.x, f.y, f.z));
    for (const auto& f : r.deskewed->less_flat)
      job.planes_body.push_back(t * Eigen::Vector3f(f.x, f.y, f.z));
  }

  OdometryUpdate o;
  o.time = r.time;
  o.pose = r.pose;
  o.velocity = r.velocity;
  o.accel_bias = r.accel_bias;
  o.gyro_bias = r.gyro_bias;
  o.gravity_body = r.gravity_body;
  o.covariance = r.pose_covariance;
  o.reset = rec.reset;
  o.status = rec.reset                                            ? PoseStatus::kReset
             : r.status == estimator::OdometryStatus::kDegraded ? PoseStatus::kDegraded
                                                                  : PoseStatus::kTracking;
  return o;
}

mapping::MappingOutput EstimationChain::process_mapping(const MappingJob& job) {
  return mapper_->process(
      mapping::MappingInput{job.time, job.odometry_pose, job.edges_body, job.planes_body});
}

std::optional<EstimateUpdate> EstimationChain::process_scan(const Scan& scan, ScanRecord& rec) {
  const auto o = process_odometry(scan, rec, job_);
  if (!o) return std::nullopt;
  if (!mapping_enabled()) return fuser_.on_odometry(*o);
  const mapping::MappingOutput m = process_mapping(job_);
  rec.mapping_ns = m.process_ns;
  (void)fuser_.on_mapping(m);  // the newest odometry is older than this scan: nothing re-issued
  EstimateUpdate u = fuser_.on_odometry(*o);
  u.mapped_pose = m.pose;  // = correction * PO up to rounding; mapped.tum keeps the refiner's own
  return u;
}

EstimateUpdate EstimateFuser::make(const OdometryUpdate& o, bool reset) const {
  EstimateUpdate u;
  u.time = o.time;
  u.odometry_pose = o.pose;
  u.mapped_pose = correction_ * o.pose;
  u.mapped = mapped_;
  u.state.time = o.time;
  u.state.p = u.mapped_pose.translation();
  u.state.q = Eigen::Quaterniond(u.mapped_pose.linear()).normalized();
  u.state.v = correction_.linear() * o.velocity;
  u.state.ba = o.accel_bias;
  u.state.bg = o.gyro_bias;
  u.state.g = u.mapped_pose.linear() * o.gravity_body;
  u.covariance = o.covariance;
  u.reset = reset;
  // A reset is reported once, with the odometry that had it.
  u.status = o.status == PoseStatus::kReset && !reset ? PoseStatus::kTracking : o.status;
  return u;
}

EstimateUpdate EstimateFuser::on_odometry(const OdometryUpdate& o) {
  newest_ = o;
  have_odometry_ = true;
  return make(o, o.reset);
}

std::optional<EstimateUpdate> EstimateFuser::on_mapping(const mapping::MappingOutput& m) {
  correction_ = m.correction;
  mapped_ = true;
  if (!have_odometry_ || newest_.time < m.time) return std::nullopt;
  return make(newest_, false);  // a reset was reported with the odometry already
}

pipeline::PoseSample to_pose_sample(const fusion::PublishedPose& p) {
  pipeline::PoseSample s;
  s.time = p.time;
  s.status = p.status;
  s.reset_counter = static_cast<std::uint8_t>(p.reset_counter & 0xFFU);
  s.position = {p.p.x(), p.p.y(), p.p.z()};
  s.orientation = {p.q.w(), p.q.x(), p.q.y(), p.q.z()};
  s.velocity = {p.v.x(), p.v.y(), p.v.z()};
  s.angular_rate = {p.omega.x(), p.omega.y(), p.omega.z()};
  s.covariance_valid = p.status != PoseStatus::kInitializing;
  for (int r = 0; r < 6; ++r) {
    for (int c = r; c < 6; ++c) {
      s.covariance[static_cast<std::size_t>(pipeline::upper_triangle_index(r, c))] =
          static_cast<float>(p.covariance(r, c));
    }
  }
  return s;
}

OutputStage::OutputStage(pipeline::PosePublisher* publisher, TumWriter* poses,
                         PoseCovarianceWriter* covariance)
    : predictor_(fusion::PredictorParams{}),
      publisher_(publisher),
      poses_(poses),
      covariance_(covariance) {}

pipeline::PoseSample OutputStage::process_imu(const ImuSample& s, TimeNs now) {
  const fusion::PublishedPose p = predictor_.process_imu(s);
  if (poses_ != nullptr) poses_->write(p.time, p.p, p.q);
  if (covariance_ != nullptr) covariance_->write(p.time, p.status, p.covariance);
  const pipeline::PoseSample sample = to_pose_sample(p);
  count_status(p.status);
  if (publisher_ != nullptr) {
    if (publisher_->publish(sample, now)) ++published_;
    drop_log_.maybe_log(*publisher_, now);
  }
  return sample;
}

void StreamDropLog::maybe_log(const pipeline::PosePublisher& publisher, TimeNs now) {
  if (now < next_) return;
  for (std::size_t i = 0; i < publisher.size() && i < last_.size(); ++i) {
    const pipeline::StreamStats st = publisher.stream(i).stats();
    const std::uint64_t dropped = st.sink.would_block + st.sink.send_errors;
    if (dropped == last_[i]) continue;
    spdlog::warn("output stream {} ({}): {} dropped (+{}): {} line/socket full, {} send errors "
                 "(last: {})",
                 i, publisher.stream(i).sink().description(), dropped, dropped - last_[i],
                 st.sink.would_block, st.sink.send_errors, std::strerror(st.sink.last_errno));
    last_[i] = dropped;
    next_ = now + 60 * kNsPerSec;
  }
}

void OutputStage::count_status(PoseStatus s) noexcept {
  const auto i = static_cast<std::size_t>(s);
  if (i < status_.poses.size()) ++status_.poses[i];
  if (s == PoseStatus::kImuOnly) {
    imu_only_ = true;
  } else if (imu_only_ && (s == PoseStatus::kTracking || s == PoseStatus::kDegraded)) {
    imu_only_ = false;  // back to lidar tracking, possibly through a reset
    ++status_.imu_only_recoveries;
  }
}

void OutputStage::process_estimate(const EstimateUpdate& u) {
  predictor_.process_estimate(u.state, u.covariance, u.status, u.reset);
}

}  // namespace lins::app
