// What a replay writes (TUM files, stats.json, optional live publishing) and the counters every
// run reports.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "lins/core/config.hpp"
#include "lins/io/source.hpp"
#include "lins/pipeline/pose_publisher.hpp"
#include "processing_chain.hpp"
#include "run_stats.hpp"
#include "lins/frontend/imu_front_end.hpp"
#include "lins/frontend/lidar_front_end.hpp"

namespace lins::app {

/// Every output is written under a temporary name (NAME.tmp, atomic_file.hpp) and only
/// finish() puts them in place: a failed run leaves an earlier run's files in DIR untouched.
struct ReplayOutputs {
  /// Opens DIR/odometry.tum.tmp, mapped.tum.tmp, poses.tum.tmp, poses.cov.tmp; when `publish`,
  /// the output streams (output.streams or output.destination / output.format).
  ReplayOutputs(const std::filesystem::path& dir, const Config& config, bool publish);
  /// Not finished: every temporary file is removed.
  ~ReplayOutputs();
  ReplayOutputs(const ReplayOutputs&) = delete;
  ReplayOutputs& operator=(const ReplayOutputs&) = delete;
  /// Where the map is saved before finish() renames it to DIR/map.pcd.
  [[nodiscard]] std::filesystem::path map_staging() const;
  /// Writes stats.json, checks, fsyncs and renames every output (the map when it was saved);
  /// throws std::runtime_error naming the file on a write error (then nothing is renamed).
  void finish();

  std::filesystem::path dir;
  std::unique_ptr<TumWriter> odometry;
  std::unique_ptr<TumWriter> mapped;
  std::unique_ptr<TumWriter> poses;
  std::unique_ptr<PoseCovarianceWriter> poses_covariance;  ///< poses.cov, line by line with poses
  std::unique_ptr<pipeline::PosePublisher> publisher;
  RunStats stats;
};

/// The streams of output.streams (or the output.destination / output.format shorthand) with
/// mavlink.system_id / component_id; throws std::invalid_argument on a bad format.
[[nodiscard]] pipeline::PublisherConfig publisher_config(const Config& config);
/// Start-up warnings about the streams: a serial stream whose messages do not fit its baud
/// (bytes per message x rate vs baud / 10 bytes/s, with the numbers), a rate above the IMU's.
[[nodiscard]] std::vector<std::string> output_stream_warnings(const Config& config);
/// Logs each stream (format, where, ids, rate) and the warnings above.
void log_output_streams(const Config& config);
/// publisher.sent, .status_sent, .heartbeats, .would_block, .send_errors (all streams) and
/// publisher.streamN.sent, .decimated, .heartbeats, .status_sent, .would_block,
/// .partial_writes, .send_errors per stream.
void add_publisher_counters(RunStats& s, const pipeline::PosePublisher& p);

void add_frontend_counters(RunStats& s, const LidarFrontEnd& lidar, const ImuFrontEnd& imu);
/// PREFIX.records, .filtered (wrong sender / port), .oversize, .truncated, .fragments,
/// .malformed, .errors, .disconnects, .reconnects of one input (io::SourceStats).
void add_source_counters(RunStats& s, const std::string& prefix, const io::SourceStats& stats);

/// Logs an input's drop and reconnect counters when one changed since the last line ("source
/// lidar udp:...: filtered 12 (+12), oversize 0, ..."): at most once per `period`, except that a
/// change of disconnects / reconnects (a serial device lost or back) is logged at once.
/// Called by the thread that reads the source, so it reads the counters without a race.
class SourceCounterLog {
 public:
  explicit SourceCounterLog(std::string what,
                            std::chrono::seconds period = std::chrono::seconds(60))
      : what_(std::move(what)), period_(period) {}
  void maybe_log(const io::SourceStats& stats, std::chrono::steady_clock::time_point now);

 private:
  std::string what_;
  std::chrono::seconds period_;
  std::chrono::steady_clock::time_point next_{};
  io::SourceStats last_;
};
void add_chain_counters(RunStats& s, const EstimationChain& chain);
/// output.published, output.estimates_too_old and the published poses per status
/// (poses.tracking, poses.degraded, poses.imu_only, poses.initializing, poses.reset,
/// poses.imu_only_recoveries).
void add_output_counters(RunStats& s, const OutputStage& output);

}  // namespace lins::app
