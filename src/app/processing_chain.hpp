// The estimation chain and the output stage, as plain objects (ARCHITECTURE.md data flow):
//   EstimationChain: LidarInertialOdometry (PO per scan) -> MapRefiner (MRO) -> EstimateUpdate
//   OutputStage:     ImuRatePredictor at IMU rate -> PosePublisher and/or poses.tum
// `linsd replay --deterministic` calls them from one thread; `linsd run` from one thread each.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lins/common/imu_types.hpp"
#include "lins/common/scan.hpp"
#include "lins/core/config.hpp"
#include "lins/estimator/lidar_inertial_odometry.hpp"
#include "lins/fusion/imu_rate_predictor.hpp"
#include "lins/mapping/map_refiner.hpp"
#include "lins/pipeline/pose_publisher.hpp"
#include "lins/pipeline/pose_sample.hpp"

namespace lins::app {

/// What the chain hands to the output stage after a scan.
struct EstimateUpdate {
  TimeNs time = 0;
  fusion::NavState state;  ///< map-refined (MRO) when mapping refined the scan, else PO
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  PoseStatus status = PoseStatus::kTracking;
  bool reset = false;
  Eigen::Isometry3d odometry_pose = Eigen::Isometry3d::Identity();  ///< PO
  Eigen::Isometry3d mapped_pose = Eigen::Isometry3d::Identity();    ///< MRO
  bool mapped = false;
};

/// Per-scan figures for stats.json (timings are informational and never affect results).
struct ScanRecord {
  estimator::StageTimings timings;
  std::int64_t mapping_ns = 0;
  estimator::FeatureCounts features;
  std::uint32_t iterations = 0;
  bool degenerate = false;
  bool reset = false;
  bool converged = false;
};

/// Writes "time x y z qx qy qz qw" lines (TUM; time in seconds).
class TumWriter {
 public:
  explicit TumWriter(const std::string& path);  ///< throws std::runtime_error naming the file
  void write(TimeNs t, const Eigen::Vector3d& p, const Eigen::Quaterniond& q);
  void write(TimeNs t, const Eigen::Isometry3d& pose) {
    write(t, pose.translation(), Eigen::Quaterniond(pose.linear()));
  }
  void flush() { out_.flush(); }
  [[nodiscard]] std::uint64_t lines() const noexcept { return lines_; }

 private:
  std::ofstream out_;
  std::uint64_t lines_ = 0;
};

class EstimationChain {
 public:
  EstimationChain(const Config& config, const LidarGeometry& geometry);

  void process_imu(const ImuSample& s) { lio_.process_imu(s); }
  /// Runs LIO and mapping on one scan. Returns nothing while the filter initializes.
  [[nodiscard]] std::optional<EstimateUpdate> process_scan(const Scan& scan, ScanRecord& record);

  [[nodiscard]] const estimator::LidarInertialOdometry& lio() const noexcept { return lio_; }
  [[nodiscard]] const mapping::MapRefiner& mapper() const noexcept { return *mapper_; }

 private:
  void features_to_body(const estimator::OdometryResult& r);

  estimator::LidarInertialOdometry lio_;
  std::unique_ptr<mapping::MapRefiner> mapper_;
  std::vector<Eigen::Vector3f> edges_body_;
  std::vector<Eigen::Vector3f> planes_body_;
};

/// Converts the predictor's output to the published message type.
[[nodiscard]] pipeline::PoseSample to_pose_sample(const fusion::PublishedPose& p);

class OutputStage {
 public:
  /// `publisher` and `poses` are optional (nullptr) and not owned.
  OutputStage(pipeline::PosePublisher* publisher, TumWriter* poses);

  /// One IMU sample in, one pose out; `now` (steady clock ns) paces the MAVLink heartbeat.
  pipeline::PoseSample process_imu(const ImuSample& s, TimeNs now);
  void process_estimate(const EstimateUpdate& u);
  [[nodiscard]] std::uint64_t published() const noexcept { return published_; }
  [[nodiscard]] std::uint64_t estimates_too_old() const noexcept {
    return predictor_.estimates_too_old();
  }

 private:
  fusion::ImuRatePredictor predictor_;
  pipeline::PosePublisher* publisher_;
  TumWriter* poses_;
  std::uint64_t published_ = 0;
};

}  // namespace lins::app
