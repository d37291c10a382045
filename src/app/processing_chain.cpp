#include "processing_chain.hpp"

#include <cstdio>
#include <stdexcept>

namespace lins::app {

TumWriter::TumWriter(const std::string& path) : out_(path) {
  if (!out_) throw std::runtime_error("cannot write " + path);
}

void TumWriter::write(TimeNs t, const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  char line[256];
  std::snprintf(line, sizeof line, "%.9f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", to_seconds(t),
                p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w());
  out_ << line;
  ++lines_;
}

EstimationChain::EstimationChain(const Config& config, const LidarGeometry& geometry)
    : lio_(config, geometry),
      mapper_(std::make_unique<mapping::MapRefiner>(mapping::params_from_config(config.mapping))) {
  const auto& p = lio_.params();
  edges_body_.reserve(p.max_scan_points);
  planes_body_.reserve(p.max_scan_points);
}

void EstimationChain::features_to_body(const estimator::OdometryResult& r) {
  edges_body_.clear();
  planes_body_.clear();
  if (r.deskewed == nullptr) return;
  const Eigen::Isometry3f t = r.lidar_in_body.cast<float>();
  for (const auto& f : r.deskewed->less_sharp)
    edges_body_.push_back(t * Eigen::Vector3f(f.x, f.y, f.z));
  for (const auto& f : r.deskewed->less_flat)
    planes_body_.push_back(t * Eigen::Vector3f(f.x, f.y, f.z));
}

std::optional<EstimateUpdate> EstimationChain::process_scan(const Scan& scan, ScanRecord& rec) {
  const estimator::OdometryResult r = lio_.process_scan(scan);
  rec.timings = r.timings;
  rec.features = r.features;
  rec.iterations = r.iterations;
  rec.degenerate = r.degeneracy.degenerate;
  rec.reset = r.status == estimator::OdometryStatus::kReset;
  rec.converged = r.converged;
  if (!r.pose_valid) return std::nullopt;

  features_to_body(r);
  const mapping::MappingOutput m =
      mapper_->process(mapping::MappingInput{r.time, r.pose, edges_body_, planes_body_});
  rec.mapping_ns = m.process_ns;

  EstimateUpdate u;
  u.time = r.time;
  u.odometry_pose = r.pose;
  u.mapped_pose = m.pose;
  u.mapped = true;
  const Eigen::Matrix3d c = m.correction.linear();
  u.state.time = r.time;
  u.state.p = m.pose.translation();
  u.state.q = Eigen::Quaterniond(m.pose.linear()).normalized();
  u.state.v = c * r.velocity;
  u.state.ba = r.accel_bias;
  u.state.bg = r.gyro_bias;
  u.state.g = m.pose.linear() * r.gravity_body;
  u.covariance = r.pose_covariance;
  u.reset = rec.reset;
  u.status = rec.reset                                            ? PoseStatus::kReset
             : r.status == estimator::OdometryStatus::kDegenerate ? PoseStatus::kDegraded
                                                                  : PoseStatus::kTracking;
  return u;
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

OutputStage::OutputStage(pipeline::PosePublisher* publisher, TumWriter* poses)
    : predictor_(fusion::PredictorParams{}), publisher_(publisher), poses_(poses) {}

pipeline::PoseSample OutputStage::process_imu(const ImuSample& s, TimeNs now) {
  const fusion::PublishedPose p = predictor_.process_imu(s);
  if (poses_ != nullptr) poses_->write(p.time, p.p, p.q);
  const pipeline::PoseSample sample = to_pose_sample(p);
  if (publisher_ != nullptr && publisher_->publish(sample, now)) ++published_;
  return sample;
}

void OutputStage::process_estimate(const EstimateUpdate& u) {
  predictor_.process_estimate(u.state, u.covariance, u.status, u.reset);
}

}  // namespace lins::app
