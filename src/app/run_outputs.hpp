// What a replay writes (TUM files, stats.json, optional live publishing) and the counters every
// run reports.
#pragma once

#include <filesystem>
#include <memory>

#include "lins/core/config.hpp"
#include "lins/pipeline/pose_publisher.hpp"
#include "processing_chain.hpp"
#include "run_stats.hpp"
#include "sensor_frontends.hpp"

namespace lins::app {

struct ReplayOutputs {
  /// Opens DIR/odometry.tum, mapped.tum, poses.tum; a publisher to output.* when `publish`.
  ReplayOutputs(const std::filesystem::path& dir, const Config& config, bool publish);
  /// Writes DIR/stats.json and flushes the trajectories.
  void finish();

  std::filesystem::path dir;
  std::unique_ptr<TumWriter> odometry;
  std::unique_ptr<TumWriter> mapped;
  std::unique_ptr<TumWriter> poses;
  std::unique_ptr<pipeline::PosePublisher> publisher;
  RunStats stats;
};

[[nodiscard]] pipeline::PublisherConfig publisher_config(const OutputConfig& output);

void add_frontend_counters(RunStats& s, const LidarFrontEnd& lidar, const ImuFrontEnd& imu);
void add_chain_counters(RunStats& s, const EstimationChain& chain);
/// output.published, output.estimates_too_old and the published poses per status
/// (poses.tracking, poses.degraded, poses.imu_only, poses.initializing, poses.reset,
/// poses.imu_only_recoveries).
void add_output_counters(RunStats& s, const OutputStage& output);

}  // namespace lins::app
