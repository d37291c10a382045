// The estimation chain and the output stage, as plain objects (ARCHITECTURE.md data flow):
//   EstimationChain: LidarInertialOdometry (PO per scan) -> MapRefiner (MRO)
//   EstimateFuser:   newest PO under the newest map correction -> EstimateUpdate
//   OutputStage:     ImuRatePredictor at IMU rate -> PosePublisher and/or poses.tum
// `linsd replay --deterministic` calls them from one thread (EstimationChain::process_scan);
// `linsd run` runs odometry, mapping and output on a thread each, so a slow map refinement
// never delays the odometry or the IMU-rate output.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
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
#include "atomic_file.hpp"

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

/// One scan's pure odometry (PO), as the estimator hands it to the fuser.
struct OdometryUpdate {
  TimeNs time = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< PO: body in world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< world frame
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d gravity_body = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  PoseStatus status = PoseStatus::kTracking;
  bool reset = false;
};

/// One scan's work for the mapping stage: the PO pose and the deskewed features in the IMU body
/// frame. Buffers are reserved at construction (handed between threads by index).
struct MappingJob {
  explicit MappingJob(std::size_t capacity = 0) {
    edges_body.reserve(capacity);
    planes_body.reserve(capacity);
  }
  TimeNs time = 0;
  Eigen::Isometry3d odometry_pose = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3f> edges_body;
  std::vector<Eigen::Vector3f> planes_body;
};

/// Publishes the newest pure odometry under the newest map correction (MRO = correction * PO):
/// between map updates the odometry carries the pose, and a late map result re-issues the
/// newest odometry under its correction.
class EstimateFuser {
 public:
  [[nodiscard]] EstimateUpdate on_odometry(const OdometryUpdate& o);
  /// A refinement finished; returns the newest odometry under the new correction when that
  /// odometry is not older than the refined scan (otherwise the next on_odometry applies it).
  [[nodiscard]] std::optional<EstimateUpdate> on_mapping(const mapping::MappingOutput& m);

 private:
  [[nodiscard]] EstimateUpdate make(const OdometryUpdate& o, bool reset) const;

  Eigen::Isometry3d correction_ = Eigen::Isometry3d::Identity();
  bool mapped_ = false;
  bool have_odometry_ = false;
  OdometryUpdate newest_;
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
/// A TUM trajectory written to PATH.tmp (AtomicFile): commit() checks every write, fsyncs and
/// renames it to PATH; without commit() the temporary file is removed and PATH is untouched.
class TumWriter {
 public:
  explicit TumWriter(const std::string& path);  ///< throws std::runtime_error naming the file
  void write(TimeNs t, const Eigen::Vector3d& p, const Eigen::Quaterniond& q);
  void write(TimeNs t, const Eigen::Isometry3d& pose) {
    write(t, pose.translation(), Eigen::Quaterniond(pose.linear()));
  }
  /// Flush + fsync; throws std::runtime_error "writing PATH: REASON" (e.g. a full disk).
  void finish() { out_.finish(); }
  /// finish(), then the rename over PATH.
  void commit() { out_.commit(); }
  [[nodiscard]] std::uint64_t lines() const noexcept { return lines_; }

 private:
  AtomicFile out_;
  std::uint64_t lines_ = 0;
};

/// Writes "time status c_xx c_xy c_xz c_yy c_yz c_zz" lines beside poses.tum (poses.cov): the
/// published position covariance (m^2, world frame) and PoseStatus of each IMU-rate pose, so
/// the published uncertainty can be checked against the real error (NEES, docs/accuracy.md).
class PoseCovarianceWriter {
 public:
  explicit PoseCovarianceWriter(const std::string& path);  ///< throws naming the file
  void write(TimeNs t, PoseStatus status, const Eigen::Matrix<double, 6, 6>& covariance);
  void finish() { out_.finish(); }
  void commit() { out_.commit(); }

 private:
  AtomicFile out_;
};

class EstimationChain {
 public:
  EstimationChain(const Config& config, const LidarGeometry& geometry);

  void process_imu(const ImuSample& s) { lio_.process_imu(s); }
  /// LIO on one scan; fills `job` for the mapping stage. Nothing while the filter initializes.
  [[nodiscard]] std::optional<OdometryUpdate> process_odometry(const Scan& scan,
                                                               ScanRecord& record, MappingJob& job);
  /// The mapping stage. Shares no state with process_odometry, so the two may run on two
  /// threads (one thread each).
  [[nodiscard]] mapping::MappingOutput process_mapping(const MappingJob& job);
  /// Odometry, mapping and fusion of one scan on the calling thread (deterministic replay).
  [[nodiscard]] std::optional<EstimateUpdate> process_scan(const Scan& scan, ScanRecord& record);
  /// Feature capacity of a MappingJob.
  [[nodiscard]] std::size_t job_capacity() const noexcept { return lio_.params().max_scan_points; }

  [[nodiscard]] const estimator::LidarInertialOdometry& lio() const noexcept { return lio_; }
  /// mapping.enabled: false builds no map refiner (no MRO, no map).
  [[nodiscard]] bool mapping_enabled() const noexcept { return mapper_ != nullptr; }
  /// Only with mapping_enabled().
  [[nodiscard]] const mapping::MapRefiner& mapper() const noexcept { return *mapper_; }

 private:
  estimator::LidarInertialOdometry lio_;
  std::unique_ptr<mapping::MapRefiner> mapper_;
  MappingJob job_;  ///< process_scan's own job
  EstimateFuser fuser_;
};

/// Converts the predictor's output to the published message type.
[[nodiscard]] pipeline::PoseSample to_pose_sample(const fusion::PublishedPose& p);

/// How many published poses carried each status, and how often IMU-only ended in tracking.
struct PoseStatusCounts {
  std::array<std::uint64_t, 5> poses{};      ///< indexed by PoseStatus
  std::uint64_t imu_only_recoveries = 0;  ///< kImuOnly spells that ended in kTracking/kDegraded
  [[nodiscard]] std::uint64_t of(PoseStatus s) const noexcept {
    return poses[static_cast<std::size_t>(s)];
  }
};

/// Warns at most once a minute (steady clock) when an output stream dropped messages since the
/// last warning: "output stream 1 (serial /dev/ttyS1 @ 57600): 312 dropped (+312) ...". Nothing is
/// formatted (nor allocated) while no stream drops.
class StreamDropLog {
 public:
  void maybe_log(const pipeline::PosePublisher& publisher, TimeNs now);

 private:
  TimeNs next_ = 0;
  std::array<std::uint64_t, kMaxOutputStreams> last_{};
};

class OutputStage {
 public:
  /// `publisher`, `poses` and `covariance` are optional (nullptr) and not owned.
  OutputStage(pipeline::PosePublisher* publisher, TumWriter* poses,
              PoseCovarianceWriter* covariance = nullptr);

  /// One IMU sample in, one pose out; `now` (steady clock ns) paces the MAVLink heartbeat.
  pipeline::PoseSample process_imu(const ImuSample& s, TimeNs now);
  void process_estimate(const EstimateUpdate& u);
  [[nodiscard]] std::uint64_t published() const noexcept { return published_; }
  [[nodiscard]] std::uint64_t estimates_too_old() const noexcept {
    return predictor_.estimates_too_old();
  }
  [[nodiscard]] const PoseStatusCounts& status_counts() const noexcept { return status_; }
  [[nodiscard]] const fusion::ImuRatePredictor& predictor() const noexcept { return predictor_; }

 private:
  void count_status(PoseStatus s) noexcept;

  fusion::ImuRatePredictor predictor_;
  pipeline::PosePublisher* publisher_;
  StreamDropLog drop_log_;
  TumWriter* poses_;
  PoseCovarianceWriter* covariance_;
  std::uint64_t published_ = 0;
  PoseStatusCounts status_;
  bool imu_only_ = false;
};

}  // namespace lins::app
